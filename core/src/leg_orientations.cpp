#include "paradyn/algorithms.hpp"
#include "positions.hpp"

namespace paradyn {

LegOrientations leg_orientations(const Model& model, const Data& data, int i) {
  const Leg& leg = model.leg(i);
  const Mat3& carrier = data.carrier_rotation[i];
  const bool turns = stages::carrier_turns(leg);
  const stages::HookeComponents<double> h = stages::hooke_components(leg, turns, carrier, data.leg_axis[i]);
  LegOrientations out;
  if (!(h.sin_psi > 0.0)) {
    out.cross.setConstant(std::numeric_limits<double>::quiet_NaN());
    out.leg.setConstant(std::numeric_limits<double>::quiet_NaN());
    return out;
  }
  // From the components rather than the angles: cos phi10 = v / sin psi,
  // sin phi10 = -w / sin psi; phi21 = psi - beta with (cos psi, sin psi) =
  // (-u, sin psi).
  detail::rotation(leg.hooke_axis, h.v / h.sin_psi, -h.w / h.sin_psi, out.cross);
  Mat3 phi21_rotation;
  detail::rotation(leg.hooke_second_axis, h.sin_psi * leg.sin_beta - h.u * leg.cos_beta,
                   h.sin_psi * leg.cos_beta + h.u * leg.sin_beta, phi21_rotation);
  if (turns) out.cross = carrier * out.cross;
  out.leg.noalias() = out.cross * phi21_rotation;
  return out;
}

}  // namespace paradyn
