// The parameters the actuator forces are linear in (Gautier and Khalil):
// force = Y(q, qd, qdd) pi (regressor.hpp). pi holds every body's mass
// properties about a reference point and every actuator's friction, in the
// config's own terms, group by group (docs/identification.md).
#pragma once

#include <cstdint>
#include <string>

namespace paradyn {

enum class InertialKind : std::uint8_t {
  rigid,       // m, m c (3), the inertia about the reference point (6: xx, xy, xz, yy, yz, zz), in the body's axes
  axial,       // m, m c along the axis, the transverse inertia about the reference point, the axial inertia
  point_mass,  // m: a body that only translates
  friction,    // an actuator's viscous and Coulomb coefficients
};

// How many parameters a group of that kind holds.
constexpr int parameter_count(InertialKind kind) {
  switch (kind) {
    case InertialKind::rigid: return 10;
    case InertialKind::axial: return 4;
    case InertialKind::point_mass: return 1;
    case InertialKind::friction: return 2;
  }
  return 0;
}

// The names of a group's parameters, after the group's own ("platform.mz").
const char* parameter_name(InertialKind kind, int index);

// Where a body's parameters are taken about.
enum class ReferencePoint : std::uint8_t {
  origin,      // its chain body's reference point (a chain joint's point, a leg's Hooke centre)
  ball_joint,  // its leg's ball joint (a UPS piston, whose com the config measures from there)
  platform,    // G
};

// One body's parameters in pi (or one actuator's friction), and where the
// body is: which chain, which body of it, its reference point and, for an
// axisymmetric body, the sign of its axis along the leg's n.
struct InertialGroup {
  InertialKind kind = InertialKind::rigid;
  std::string name;  // "platform", "chain.z", "leg.A.piston", "leg.A.friction"
  int first = 0;     // its first parameter in pi, a column of Y
  int leg = -1;      // its leg; -1: the passive chain (and the platform)
  int body = 0;      // its body in that chain; the platform: the chain's last
  ReferencePoint reference = ReferencePoint::origin;
  double direction = 1.0;
};

}  // namespace paradyn
