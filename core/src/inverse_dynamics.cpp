#include "paradyn/algorithms.hpp"

namespace paradyn {

void inverse_dynamics(const Model& model, Data& data) {
  const Vec3 gravity(0.0, 0.0, -model.gravity());
  // eq. (20): the power of the actuator forces in a virtual motion equals the
  // power of every body's inertia and weight wrench; with a unit rate of
  // actuator j only, f_j = sum over legs of (virtual joint rates) . (joint
  // generalised inertia forces of eq. 21).
  for (Chain& leg : data.leg) chain_wrenches(leg, gravity);  // the legs first: they overlap
  data.force.setZero();
  for (int c = 0; c < kLegs; ++c) data.force += data.virtual_rates[c].transpose() * data.leg[c].generalized_force;
  data.power = data.force.cwiseProduct(data.stroke_rate);  // p32 = v32 f32
}

}  // namespace paradyn
