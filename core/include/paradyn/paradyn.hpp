// paradyn: kinematics and dynamics of parallel robots with a passive chain
// and UPS or PUS legs, after Zhang & Staicu. Include this one header.
#pragma once

#include "paradyn/algorithms.hpp"
#include "paradyn/assembly_modes.hpp"
#include "paradyn/assembly_search.hpp"
#include "paradyn/batch.hpp"
#include "paradyn/control.hpp"
#include "paradyn/data.hpp"
#include "paradyn/diagnostics.hpp"
#include "paradyn/dynamics.hpp"
#include "paradyn/energy.hpp"
#include "paradyn/forward_kinematics.hpp"
#include "paradyn/legs.hpp"
#include "paradyn/limits.hpp"
#include "paradyn/mechanism.hpp"
#include "paradyn/model.hpp"
#include "paradyn/newton_euler.hpp"
#include "paradyn/paper.hpp"
#include "paradyn/stiffness.hpp"
#include "paradyn/workspace.hpp"
