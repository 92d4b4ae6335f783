#include "sim_core/interference/propeller_wing.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "sim_core/components/rotor_steady.h"
#include "sim_core/config/rotor_config.h"

namespace evtol {

SlipstreamParams read_slipstream_params(const ConfigNode& node) {
  MapReader sr(node);
  SlipstreamParams sp;
  sp.contraction_length_over_r = sr.positive("contraction_length_over_r");
  sp.peak_offset_over_r0 = sr.positive("peak_offset_over_r0");
  sp.initial_spread_over_r0 = sr.positive("initial_spread_over_r0");
  sp.tangential_spread_ratio = sr.positive("tangential_spread_ratio");
  sp.spread_rate = sr.positive("spread_rate");
  sp.swirl_width_over_rs = sr.positive("swirl_width_over_rs");
  sp.profile_drag_coefficient = sr.non_negative("profile_drag_coefficient");
  sp.coflow_spread = sr.choice("coflow_spread", {"velocity_ratio", "none"}) == "velocity_ratio"
                         ? SlipstreamParams::CoflowSpread::kVelocityRatio
                         : SlipstreamParams::CoflowSpread::kNone;
  sr.finish();
  return sp;
}

WingPropellers read_wing_propellers(const ConfigNode& node, const std::string& base) {
  namespace fs = std::filesystem;
  MapReader m(node);
  WingPropellers w;
  w.advance_ratio = m.positive("advance_ratio");
  w.slipstream = read_slipstream_params(m.required("slipstream"));
  const ConfigNode units = m.required("units");
  for (const ConfigNode& u : units.elements()) {
    MapReader um(u);
    const ConfigNode rf = um.required("rotor");
    const std::string file = (fs::path(base) / rf.as_string()).lexically_normal().string();
    if (!fs::exists(file)) rf.fail("no such file: " + file);
    RotorParams r = load_rotor_file(file);
    const ConfigNode hp = um.required("hub_position_body_m");
    const auto h = hp.as_doubles();
    if (h.size() != 3) hp.fail("expected [x, y, z]");
    r.hub_pos_body_m = Vec3(h[0], h[1], h[2]);
    r.direction = um.choice("direction", {"ccw", "cw"}) == "ccw" ? RotationDirection::kCounterClockwise
                                                                  : RotationDirection::kClockwise;
    um.finish();
    w.units.push_back(std::move(r));
  }
  if (w.units.empty()) units.fail("expected at least one propeller");
  m.finish();
  return w;
}

std::optional<WingPropellers> load_wing_propellers(const std::string& wing_file) {
  const ConfigNode root = ConfigNode::load_file(wing_file);
  const ConfigNode p = root.child("propellers");
  if (p.is_null()) return std::nullopt;
  return read_wing_propellers(p, std::filesystem::path(wing_file).parent_path().string());
}

PropellerWingField propeller_wing_field(const VortexLattice& lattice, const WingPropellers& props,
                                        const Vec3& vel_air_body, double rho, double sound) {
  PropellerWingField f;
  f.velocity_body_mps.assign(lattice.panels().size(), Vec3::Zero());
  const SlipstreamModel model(props.slipstream);
  const double V = vel_air_body.norm();
  for (std::size_t k = 0; k < props.units.size(); ++k) {
    const RotorParams& p = props.units[k];
    const Rotor rotor(p);
    const double n = V / (props.advance_ratio * 2.0 * p.radius_m);  // rev/s
    const Mat3 R_body_hub = p.q_body_hub.toRotationMatrix();
    SteadyCondition c{2.0 * std::numbers::pi * n, 0.0, R_body_hub.transpose() * (-vel_air_body), rho, sound};
    const SteadyResult r = solve_steady(rotor, c, 4);
    if (!r.converged) throw std::runtime_error("propeller " + std::to_string(k) + ": no steady state");
    SlipstreamInput in;
    in.hub_body_m = p.hub_pos_body_m;
    in.normal_body = R_body_hub.col(2);
    const double s = static_cast<double>(static_cast<int>(p.direction));
    in.spin_body = -s * R_body_hub.col(2);  // the rotor spins at -s Omega z_hub
    in.vel_air_hub_body_mps = vel_air_body;
    in.induced_mps = r.inflow.l0 * c.omega_radps * p.radius_m;
    in.torque_nm = r.mean.torque_nm;
    in.density_kgpm3 = rho;
    in.radius_m = p.radius_m;
    if (k == 0) f.thrust_coefficient = r.mean.thrust_n / (rho * n * n * std::pow(2.0 * p.radius_m, 4));
    const Slipstream w(model, in);
    for (std::size_t q = 0; q < f.velocity_body_mps.size(); ++q) {
      f.velocity_body_mps[q] += w.velocity_body(lattice.panels()[q].control_point);
    }
  }
  return f;
}

}  // namespace evtol
