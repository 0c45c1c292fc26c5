// Energy of the whole mechanism: a self-check of the inverse dynamics. By the
// power balance, the actuators' total power equals d/dt (kinetic + potential).
#pragma once

#include "paradyn/data.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

// sum over bodies of m v_C^2 / 2 + omega . J omega / 2. After velocities().
double kinetic_energy(const Model& model, const Data& data);

// sum over bodies of m g z_C, zero at z = 0. After positions().
double potential_energy(const Model& model, const Data& data);

// d/dt (kinetic + potential), from the bodies' accelerations:
// sum of m v_C . (a_C - g) + omega . (J eps + omega x J omega). After accelerations().
double mechanical_power(const Model& model, const Data& data);

}  // namespace paradyn
