// The dynamics regressor (Gautier and Khalil): the actuator forces are linear
// in the model's inertial and friction parameters pi (inertial.hpp),
// force = Y(q, qd, qdd) pi, Y of n x p. From the virtual powers (eq. 16,
// 20): a unit rate of actuator j alone moves each body's reference point at
// v_j and the body at omega_j, and f_j is the sum over the bodies of
// F . v_j + M . omega_j, each wrench linear in the body's parameters.
#pragma once

#include "paradyn/data.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

using RegressorRef = Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

// Y into `y` (model.legs() x model.parameter_count()), allocation-free.
// After accelerations() and virtual_velocities().
void regressor(const Model& model, const Data& data, RegressorRef y);

}  // namespace paradyn
