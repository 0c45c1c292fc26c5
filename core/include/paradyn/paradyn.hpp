// paradyn: inverse kinematics and dynamics of the 3-DOF parallel robot with
// prismatic actuators (Zhang & Staicu). Include this one header.
#pragma once

#include "paradyn/algorithms.hpp"
#include "paradyn/assembly_modes.hpp"
#include "paradyn/data.hpp"
#include "paradyn/diagnostics.hpp"
#include "paradyn/energy.hpp"
#include "paradyn/forward_kinematics.hpp"
#include "paradyn/model.hpp"
#include "paradyn/newton_euler.hpp"
#include "paradyn/workspace.hpp"
