// Control in the coordinates q, for a real-time loop: the computed-torque
// law (the inverse dynamics as feed-forward and linearisation, eq. 20-21,
// with a PD on q), and a plain PD on the strokes to compare it with; and one
// fixed-step RK4 step of the equations of motion (docs/control.md).
// Allocation-free; a controller reads its own Model (possibly not the
// plant's: a wrong payload) and writes only the Data it is given.
#pragma once

#include "paradyn/data.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

// A second-order error dynamics e'' + 2 zeta w e' + w^2 e = 0.
struct ControlGains {
  double bandwidth = 20.0;  // w, rad/s
  double damping = 1.0;     // zeta
};

// Throws std::invalid_argument naming the gain, for a bandwidth or damping
// that is not positive and finite.
void validate(const ControlGains& gains);

// tau = M(q) (qdd_ref + Kd (qd_ref - qd) + Kp (q_ref - q)) + h(q, qd),
// f = J^-T tau + f_friction, with Kp = w^2, Kd = 2 zeta w and f_friction
// the model's actuator friction at the measured stroke rates as forward
// dynamics smooths it: exact linearisation when the controller's model is
// the plant's.
class ComputedTorque {
 public:
  ComputedTorque(const Model& model, const ControlGains& gains);

  // f for the measured q, qd and the reference; `data` is scratch. Returns
  // the measured pose's failure (a singular one included).
  Status force(Data& data, VectorRef q, VectorRef qd, VectorRef q_ref, VectorRef qd_ref, VectorRef qdd_ref,
               VecX& f) const;

  const Model& model() const { return model_; }

 private:
  const Model& model_;
  double kp_, kd_;
};

// f_i = K_i (stroke_ref_i - stroke_i) + D_i (rate_ref_i - rate_i) on each
// leg alone, K_i = m_i w^2, D_i = 2 zeta w m_i, with m_i the leg's
// effective mass at home: the diagonal of J^-T M J^-1 there.
class StrokePD {
 public:
  StrokePD(const Model& model, const ControlGains& gains);

  // f for the measured q, qd (their strokes and rates by the inverse
  // kinematics) and the reference strokes and rates; `data` is scratch.
  Status force(Data& data, VectorRef q, VectorRef qd, VectorRef stroke_ref, VectorRef rate_ref, VecX& f) const;

  const VecX& stiffness() const { return stiffness_; }  // K, N/m
  const VecX& damping() const { return damping_; }      // D, N s/m

 private:
  const Model& model_;
  VecX stiffness_, damping_;
};

// One step of the classical Runge-Kutta method over dt of the plant's
// equations of motion under the forces `start`, `middle` and `end` at the
// step's start, middle and end (a force linear in time: fourth order), or
// `force` held over the step (a digital controller's zero-order hold). On
// return q, qd are the state at t + dt. Returns forward_dynamics()'s
// failure at one of the four stages (q, qd then unchanged).
Status rk4_step(const Model& model, Data& data, VecX& q, VecX& qd, VectorRef start, VectorRef middle,
                VectorRef end, double dt);
inline Status rk4_step(const Model& model, Data& data, VecX& q, VecX& qd, VectorRef force, double dt) {
  return rk4_step(model, data, q, qd, force, force, force, dt);
}

}  // namespace paradyn
