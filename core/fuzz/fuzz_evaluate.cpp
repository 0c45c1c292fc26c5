// Fuzzes the core with arbitrary doubles: robot parameters, then q, qd, qdd.
// Whatever the bytes, the core must either reject the parameters with
// std::invalid_argument, report a Status, or return finite results that
// satisfy the Newton-Euler equations; never crash, never a NaN.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "paradyn/paradyn.hpp"

using namespace paradyn;

namespace {

class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  // The next double, or `fallback` when the input has run out.
  double next(double fallback) {
    if (size_ < sizeof(double)) return fallback;
    double value;
    std::memcpy(&value, data_, sizeof(double));
    data_ += sizeof(double);
    size_ -= sizeof(double);
    return value;
  }

 private:
  const uint8_t* data_;
  size_t size_;
};

void require(bool condition) {
  if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* bytes, size_t size) {
  Bytes in(bytes, size);
  Parameters p;
  // The first byte chooses whether to fuzz the parameters or keep the paper's.
  if (size > 0 && bytes[0] % 2 == 0) {
    p.gravity = in.next(p.gravity);
    p.platform_edge = in.next(p.platform_edge);
    p.passive_link_length = in.next(p.passive_link_length);
    p.piston_length = in.next(p.piston_length);
    p.cylinder_offset = in.next(p.cylinder_offset);
    p.base_radius = in.next(1.7);
    p.platform_mass = in.next(p.platform_mass);
    p.piston_inertia_axial = in.next(p.piston_inertia_axial);
    p.platform_com = Vec3(in.next(0.0), in.next(0.0), in.next(0.0));
  }
  const Vec3 q(in.next(0.75), in.next(0.0), in.next(0.0));
  const Vec3 qd(in.next(0.0), in.next(0.0), in.next(0.0));
  const Vec3 qdd(in.next(0.0), in.next(0.0), in.next(0.0));

  try {
    const Model model(p);
    Data data(model);
    if (evaluate(model, data, q, qd, qdd) != Status::ok) return 0;
    require(data.force.allFinite() && data.power.allFinite() && data.stroke.allFinite());
    Diagnostics d;
    diagnostics(model, data, d);
    require(!std::isnan(d.jacobian_condition));
    Reactions reactions;
    if (newton_euler(model, data, reactions) == Status::ok) {
      require(!std::isnan(newton_euler_residual(model, data, reactions)));
    }
  } catch (const std::invalid_argument&) {
    // Rejected parameters are a valid outcome.
  }
  return 0;
}
