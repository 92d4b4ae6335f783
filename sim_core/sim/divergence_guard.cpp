#include "sim_core/sim/divergence_guard.h"

#include <cmath>
#include <sstream>

#include "sim_core/dynamics/rigid_body.h"

namespace evtol {
namespace {

std::string g(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

}  // namespace

std::string divergence(const StateLayout& layout, const StateSlice& body, const StateVector& x,
                       const DivergenceBounds& bounds) {
  if (!x.allFinite()) {
    for (const StateLayout::Entry& e : layout.entries()) {
      for (int i = 0; i < e.slice.size; ++i) {
        const double v = x[e.slice.offset + i];
        if (!std::isfinite(v)) return "state " + e.name + "[" + std::to_string(i) + "] is " + g(v);
      }
    }
  }
  const RigidBodyState b = RigidBody::read(body.data(x));
  const double height = -b.pos_ned_m.z();
  if (height < bounds.min_height_m || height > bounds.max_height_m) {
    return "height " + g(height) + " m outside " + g(bounds.min_height_m) + ".." + g(bounds.max_height_m) + " m";
  }
  if (b.vel_body_mps.norm() > bounds.max_speed_mps) {
    return "speed " + g(b.vel_body_mps.norm()) + " m/s above " + g(bounds.max_speed_mps) + " m/s";
  }
  if (b.omega_body_radps.norm() > bounds.max_body_rate_radps) {
    return "body rate " + g(b.omega_body_radps.norm()) + " rad/s above " + g(bounds.max_body_rate_radps) + " rad/s";
  }
  const double qn = b.q_ned_body.norm();
  if (qn < 0.5 || qn > 1.5) return "attitude quaternion norm " + g(qn) + " outside 0.5..1.5";
  return {};
}

}  // namespace evtol
