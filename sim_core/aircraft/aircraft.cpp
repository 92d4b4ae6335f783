#include "sim_core/aircraft/aircraft.h"

#include <algorithm>
#include <numbers>
#include <span>
#include <stdexcept>

#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/interpolation.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {
constexpr int kGridRadii = 6, kGridAzimuths = 10;  // the per-step wake grid on each disc
constexpr int kMaxBladeFieldReads = 64;              // a frozen field read along one blade
}  // namespace

double AircraftParams::scheduled_tilt_rad(double airspeed_mps) const {
  return interp_linear(tilt_schedule_speed_mps, tilt_schedule_rad, airspeed_mps);
}

Aircraft::Aircraft(AircraftParams p)
    : params_(std::move(p)), body_(params_.body), gear_(params_.gear), slipstream_model_(params_.interference.slipstream) {
  if (params_.tilt_schedule_speed_mps.size() < 2 ||
      params_.tilt_schedule_speed_mps.size() != params_.tilt_schedule_rad.size() ||
      !strictly_increasing(params_.tilt_schedule_speed_mps)) {
    throw std::invalid_argument("aircraft '" + params_.name + "': tilt schedule needs >= 2 increasing speeds");
  }
  body_slice_ = layout_.add("body", RigidBody::kStateSize);
  for (const RotorMount& m : params_.rotors) {
    RotorParams rp = m.rotor;
    rotors_.emplace_back(std::move(rp));
    joints_.emplace_back(m.joint);
    rotor_slices_.push_back(layout_.add(m.name + ".rotor", rotors_.back().state_size()));
    joint_slices_.push_back(layout_.add(m.name + ".tilt", TiltJoint::kStateSize));
  }
  if (params_.powertrain) {
    if (params_.powertrain->drives.size() != rotors_.size()) {
      throw std::invalid_argument("aircraft '" + params_.name + "': the powertrain has " +
                                  std::to_string(params_.powertrain->drives.size()) + " drives for " +
                                  std::to_string(rotors_.size()) + " rotors");
    }
    powertrain_.emplace(*params_.powertrain);
    powertrain_slice_ = layout_.add("powertrain", powertrain_->state_size());
  }
  if (!params_.surfaces.empty()) lattice_ = std::make_unique<VortexLattice>(params_.surfaces);
  for (const FuselageParams& f : params_.fuselages) fuselages_.emplace_back(f);
  for (const Rotor& r : rotors_) solidity_.push_back(r.params().solidity());
  for (const LiftingSurfaceParams& sf : params_.surfaces) largest_span_m_ = std::max(largest_span_m_, sf.span_m);
  const auto& tails = params_.interference.tail_surfaces;
  for (const std::string& t : tails) {
    if (std::none_of(params_.surfaces.begin(), params_.surfaces.end(), [&](const auto& s) { return s.name == t; })) {
      throw std::invalid_argument("aircraft '" + params_.name + "': interference.tail_surfaces names '" + t +
                                  "', which is not one of its lifting surfaces");
    }
  }
  if (lattice_) {
    for (const VortexPanel& pnl : lattice_->panels()) {
      const std::string& n = params_.surfaces[static_cast<std::size_t>(pnl.surface)].name;
      panel_is_tail_.push_back(std::find(tails.begin(), tails.end(), n) != tails.end());
    }
  }
}

Aircraft::Workspace Aircraft::make_workspace() const {
  Workspace w;
  w.rotor_thrust_n.assign(rotors_.size(), 0.0);
  w.joints.resize(rotors_.size());
  w.slipstreams.resize(rotors_.size());
  w.lattice_external.assign(lattice_ ? lattice_->panels().size() : 0, Vec3::Zero());
  w.lattice_air = w.lattice_external;
  w.lattice_field = w.lattice_external;
  std::size_t most = 0;
  for (const Rotor& r : rotors_) most = std::max(most, static_cast<std::size_t>(r.params().blades * r.element_count()));
  w.element_pos.assign(most, Vec3::Zero());
  w.step_joints.resize(rotors_.size());
  for (const Rotor& r : rotors_) {
    w.rotor_grid.emplace_back(static_cast<std::size_t>(kGridRadii * kGridAzimuths), Vec3::Zero());
    w.rotor_grid_at_elements.emplace_back(static_cast<std::size_t>(kGridAzimuths * r.element_count()), Vec3::Zero());
    std::vector<double> radii;
    const double r0 = r.params().hub_radius_m, r1 = r.params().radius_m;
    for (int n = 0; n < kGridRadii; ++n) radii.push_back(r0 + (n + 0.5) * (r1 - r0) / kGridRadii);
    std::vector<int> index;
    std::vector<double> weight;
    for (const BladeElement& e : r.params().elements) {  // each element's place on the grid
      const double t = std::clamp((e.r_m - radii.front()) / (radii[1] - radii[0]), 0.0, kGridRadii - 1.0);
      index.push_back(std::min(static_cast<int>(t), kGridRadii - 2));
      weight.push_back(t - index.back());
    }
    w.grid_radius.push_back(radii);
    w.grid_index.push_back(index);
    w.grid_weight.push_back(weight);
  }
  w.rotor_grid_used.assign(rotors_.size(), false);
  w.rotor_torque_nm.assign(rotors_.size(), 0.0);
  w.rotor_ground_factor.assign(rotors_.size(), 0.0);
  w.lattice_ground.assign(lattice_ ? lattice_->panels().size() : 0, Vec3::Zero());
  if (powertrain_) w.powertrain_out = powertrain_->make_output();
  for (const Rotor& r : rotors_) {
    w.rotor_external.emplace_back(static_cast<std::size_t>(r.params().blades * r.element_count()), Vec3::Zero());
  }
  if (lattice_) {
    w.lattice = lattice_->make_workspace();
    w.lattice_out = lattice_->make_output();
  }
  return w;
}

double Aircraft::rotor_speed_radps(const AircraftControls& c, const StateVector& x, int i) const {
  if (!powertrain_) return c.rotor_speed_radps[static_cast<std::size_t>(i)];
  return powertrain_->rotor_speed_radps(std::span<const double>(powertrain_slice_.data(x),
                                                                static_cast<std::size_t>(powertrain_slice_.size)),
                                        i);
}

AircraftControls Aircraft::make_controls() const {
  AircraftControls c;
  c.rotor_speed_radps.assign(rotors_.size(), 0.0);
  c.rotor_collective_rad.assign(rotors_.size(), 0.0);
  c.tilt_cmd_rad.assign(joints_.size(), 0.0);
  c.deflection_rad.assign(static_cast<std::size_t>(control_surface_count()), 0.0);
  c.rotor_throttle.assign(rotors_.size(), 0.0);
  return c;
}

// Each rotor's wake from its inflow state (pass 1 of the interference).
void Aircraft::compute_wakes(const AircraftControls& c, const StateVector& x, const RigidBodyState& s,
                             const Vec3& wind_body, double density, Workspace& ws) const {
  const bool governed = ws.ideal_governor || !powertrain_;
  const InterferenceParams& ip = params_.interference;
  for (std::size_t i = 0; i < rotors_.size(); ++i) {
    const TiltJointOutput& j = ws.joints[i];
    const Mat3 R_body_hub = j.q_body_hub.toRotationMatrix();
    const Vec3 vel_hub_body = s.vel_body_mps + s.omega_body_radps.cross(j.hub_pos_body_m) +
                              j.hub_vel_rel_body_mps - wind_body;
    const Rotor& r = rotors_[i];
    const double omega = governed ? c.rotor_speed_radps[i] : rotor_speed_radps(c, x, static_cast<int>(i));
    SlipstreamInput in;
    in.hub_body_m = j.hub_pos_body_m;
    in.normal_body = R_body_hub.col(2);
    const double spin = static_cast<double>(static_cast<int>(r.params().direction));
    in.spin_body = -spin * R_body_hub.col(2);  // the rotor's angular velocity is -s Omega z_hub
    in.vel_air_hub_body_mps = -vel_hub_body;
    in.induced_mps = std::max(0.0, r.induced_velocity_mps(Rotor::read(rotor_slices_[i].data(x)), omega, 0.0, 0.0));
    in.density_kgpm3 = density;
    in.radius_m = r.params().radius_m;
    in.torque_nm = slipstream_torque_estimate(in.induced_mps, in.vel_air_hub_body_mps, in.normal_body, omega,
                                              in.radius_m, solidity_[i], density, ip.slipstream.profile_drag_coefficient);
    if (ip.has_correction) {  // paper 4.4: VPM-fitted factors over the transition state
      double mu, alpha_s;
      rotor_flow_angles(in.vel_air_hub_body_mps, in.normal_body, omega * in.radius_m, mu, alpha_s);
      ip.correction.lookup(joint_slices_[i].data(x)[0], mu, alpha_s, in.axial_scale, in.tangential_scale);
    }
    ws.slipstreams[i] = Slipstream(slipstream_model_, in);
  }
}

bool Aircraft::wake_reaches(std::size_t source, std::size_t target, const Workspace& ws) const {
  const Slipstream& w = ws.slipstreams[source];
  if (source == target || !w.active()) return false;
  double xh, rh;
  w.wake_coordinates(ws.joints[target].hub_pos_body_m, xh, rh);
  const double R = rotors_[target].params().radius_m;
  return xh >= -R && rh <= w.reach_m(std::max(0.0, xh + R)) + R;
}

void Aircraft::lattice_wake_velocities(Workspace& ws) const {
  const InterferenceParams& ip = params_.interference;
  std::fill(ws.lattice_external.begin(), ws.lattice_external.end(), Vec3::Zero());
  const auto& panels = lattice_->panels();
  for (std::size_t k = 0; k < rotors_.size(); ++k) {
    const Slipstream& w = ws.slipstreams[k];
    if (!w.active()) continue;
    for (std::size_t q = 0; q < panels.size(); ++q) {
      if (panel_is_tail_[q] ? !ip.propeller_tail : !ip.propeller_wing) continue;
      ws.lattice_external[q] += w.velocity_body(panels[q].control_point);
    }
  }
}

void Aircraft::wakes(const AircraftControls& c, const Environment& env, const StateVector& x, Workspace& ws) const {
  const RigidBodyState s = RigidBody::read(body_slice_.data(x));
  const Mat3 R_ned_body = s.q_ned_body.normalized().toRotationMatrix();
  const double altitude = std::clamp(env.origin_altitude_m - s.pos_ned_m.z(), -2000.0, 32000.0);
  const AtmosphereSample air = isa(altitude, env.temperature_offset_k);
  // A frozen field's wind at the stage's centre of gravity, relative to the reference the
  // environment's wind holds (Environment).
  const TurbulenceFieldView& field = env.turbulence_field;
  const Vec3 field_cg_ned = field ? field.wind_ned_mps(s.pos_ned_m) : Vec3::Zero();
  const Vec3 wind_body =
      R_ned_body.transpose() * (field ? Vec3(env.wind_ned_mps + field_cg_ned - field.reference_wind_ned_mps)
                                      : env.wind_ned_mps);
  for (std::size_t i = 0; i < rotors_.size(); ++i) {
    joints_[i].evaluate({c.tilt_cmd_rad[i], 0.0}, joint_slices_[i].data(x), ws.joints[i], nullptr);
  }
  compute_wakes(c, x, s, wind_body, air.density_kgpm3, ws);
}

void Aircraft::ground_image(const Environment& env, const StateVector& x, Workspace& ws) const {
  const RigidBodyState s = RigidBody::read(body_slice_.data(x));
  const Mat3 R_ned_body = s.q_ned_body.normalized().toRotationMatrix();
  const Vec3 n_down_body = R_ned_body.transpose() * Vec3::UnitZ();
  const double height = env.ground_z_ned_m - s.pos_ned_m.z();  // of the body origin
  double lowest = std::numeric_limits<double>::infinity();
  for (const VortexPanel& p : lattice_->panels()) lowest = std::min(lowest, height - n_down_body.dot(p.control_point));
  ws.wing_image_weight = largest_span_m_ > 0.0 ? wing_image_weight(std::max(lowest, 0.0) / largest_span_m_) : 0.0;
  std::fill(ws.lattice_ground.begin(), ws.lattice_ground.end(), Vec3::Zero());
  if (ws.wing_image_weight == 0.0 || ws.lattice_out.gamma.size() != lattice_->panel_count()) {
    ws.wing_image_weight = 0.0;
    return;
  }
  lattice_->ground_image_velocities(ws.lattice_out.gamma, n_down_body, height, ws.wing_image_weight,
                                        ws.lattice_ground);
}

void Aircraft::prepare_turbulence_step(const Environment& env, const StateVector& x, Workspace& ws) const {
  ws.lattice_field_held = false;
  const TurbulenceFieldView& field = env.turbulence_field;
  if (!lattice_ || !field) return;
  const RigidBodyState s = RigidBody::read(body_slice_.data(x));
  const Mat3 R_ned_body = s.q_ned_body.normalized().toRotationMatrix();
  const Vec3 field_cg_ned = field.wind_ned_mps(s.pos_ned_m);
  const auto& panels = lattice_->panels();
  for (std::size_t q = 0; q < panels.size(); ++q) {
    ws.lattice_field[q] =
        R_ned_body.transpose() * (field.wind_ned_mps(s.pos_ned_m + R_ned_body * panels[q].control_point) - field_cg_ned);
  }
  ws.lattice_field_held = true;
}

void Aircraft::prepare_step(const AircraftControls& c, const Environment& env, const StateVector& x,
                            Workspace& ws) const {
  ws.step_field_valid = false;
  const InterferenceParams& ip = params_.interference;
  ws.wing_image_weight = 0.0;
  if (lattice_ && params_.ground_effect.wing == WingGroundEffect::kImage) ground_image(env, x, ws);
  if (!ip.any()) {
    if (ws.wing_image_weight > 0.0) {
      std::copy(ws.lattice_ground.begin(), ws.lattice_ground.end(), ws.lattice_external.begin());
      ws.step_field_valid = true;
    }
    return;
  }
  if (ws.profiler) ws.profiler->enter(ModelPart::kInterference);
  wakes(c, env, x, ws);
  if (lattice_ && (ip.propeller_wing || ip.propeller_tail)) {
    lattice_wake_velocities(ws);
    if (ws.wing_image_weight > 0.0) {
      for (std::size_t q = 0; q < ws.lattice_external.size(); ++q) ws.lattice_external[q] += ws.lattice_ground[q];
    }
  } else if (lattice_ && ws.wing_image_weight > 0.0) {
    std::copy(ws.lattice_ground.begin(), ws.lattice_ground.end(), ws.lattice_external.begin());
  }
  // Each disc's wake velocities on a polar grid in its hub frame (radius x azimuth,
  // the blade-azimuth convention of Rotor::element_position_hub), for the blades to
  // read at their positions during the step.
  for (std::size_t i = 0; i < rotors_.size() && ip.propeller_propeller; ++i) {
    std::vector<Vec3>& g = ws.rotor_grid[i];
    std::fill(g.begin(), g.end(), Vec3::Zero());
    ws.rotor_grid_used[i] = false;
    const Rotor& r = rotors_[i];
    const Mat3 R_body_hub = ws.joints[i].q_body_hub.toRotationMatrix();
    const double sdir = static_cast<double>(static_cast<int>(r.params().direction));
    for (std::size_t k = 0; k < rotors_.size(); ++k) {
      if (!wake_reaches(k, i, ws)) continue;
      for (int m = 0; m < kGridAzimuths; ++m) {
        const double psi = 2.0 * std::numbers::pi * m / kGridAzimuths;
        const Vec3 dir = R_body_hub * Vec3(std::cos(psi), -sdir * std::sin(psi), 0.0);
        for (int n = 0; n < kGridRadii; ++n) {
          const Vec3 p = ws.joints[i].hub_pos_body_m + ws.grid_radius[i][static_cast<std::size_t>(n)] * dir;
          const Vec3 v = ws.slipstreams[k].velocity_body(p);
          if (v.x() != 0.0 || v.y() != 0.0 || v.z() != 0.0) {
            g[static_cast<std::size_t>(m * kGridRadii + n)] += R_body_hub.transpose() * v;
            ws.rotor_grid_used[i] = true;
          }
        }
      }
    }
    // The grid's radial interpolation at each element's radius, once per step: the blades
    // read it at every stage (derivative()) with their azimuth's weights only.
    if (!ws.rotor_grid_used[i]) continue;
    const int ne = r.element_count();
    std::vector<Vec3>& at = ws.rotor_grid_at_elements[i];
    for (int m = 0; m < kGridAzimuths; ++m) {
      const Vec3* gm = &g[static_cast<std::size_t>(m * kGridRadii)];
      for (int e = 0; e < ne; ++e) {
        const int n0 = ws.grid_index[i][static_cast<std::size_t>(e)];
        const double wn = ws.grid_weight[i][static_cast<std::size_t>(e)];
        at[static_cast<std::size_t>(m * ne + e)] = (1.0 - wn) * gm[n0] + wn * gm[n0 + 1];
      }
    }
  }
  ws.step_field_valid = true;
}

void Aircraft::derivative(const AircraftControls& c, const Environment& env, const StateVector& x,
                          StateVector& xdot, Workspace& ws, AircraftLoads* loads_out) const {
  if (c.rotor_speed_radps.size() != rotors_.size() || c.rotor_collective_rad.size() != rotors_.size() ||
      c.tilt_cmd_rad.size() != joints_.size() ||
      static_cast<int>(c.deflection_rad.size()) != control_surface_count()) {
    throw std::invalid_argument("aircraft '" + params_.name + "': controls sized for another aircraft");
  }
  const RigidBodyState s = RigidBody::read(body_slice_.data(x));
  const Mat3 R_ned_body = s.q_ned_body.normalized().toRotationMatrix();
  const double altitude = std::clamp(env.origin_altitude_m - s.pos_ned_m.z(), -2000.0, 32000.0);
  const AtmosphereSample air = isa(altitude, env.temperature_offset_k);
  // A frozen field's wind at the stage's centre of gravity, relative to the reference the
  // environment's wind holds (Environment).
  const TurbulenceFieldView& field = env.turbulence_field;
  const Vec3 field_cg_ned = field ? field.wind_ned_mps(s.pos_ned_m) : Vec3::Zero();
  const Vec3 wind_body =
      R_ned_body.transpose() * (field ? Vec3(env.wind_ned_mps + field_cg_ned - field.reference_wind_ned_mps)
                                      : env.wind_ned_mps);
  const Vec3 vel_air_body = wind_body - s.vel_body_mps;  // air relative to the CG
  // The wind's gradient over the airframe, body axes (Environment).
  const bool graded = !env.wind_gradient_ned_per_s.isZero(0.0);
  const Mat3 G_body = graded ? Mat3(R_ned_body.transpose() * env.wind_gradient_ned_per_s * R_ned_body) : Mat3::Zero();
  AircraftLoads loads;
  if (ws.rotor_thrust_n.size() != rotors_.size() || ws.joints.size() != rotors_.size()) {
    throw std::invalid_argument("aircraft '" + params_.name + "': workspace made for another aircraft");
  }
  DerivativeProfiler* const prof = ws.profiler;
  if (prof) prof->enter(ModelPart::kRotorAero);
  const bool governed = ws.ideal_governor || !powertrain_;
  const InterferenceParams& ip = params_.interference;
  // Interference: the per-step field when prepare_step() made one (the simulation's
  // RK4 steps), otherwise the wakes of this very state (analysis: exact and pure).
  // prepare_step() keeps its own joint outputs, so the wakes do not move with the
  // stage states below.
  const bool stepped = ws.step_field_valid;
  std::vector<TiltJointOutput>& joint_now = stepped ? ws.step_joints : ws.joints;  // ws.joints: the field's
  for (std::size_t i = 0; i < rotors_.size(); ++i) {
    joints_[i].evaluate({c.tilt_cmd_rad[i], 0.0}, joint_slices_[i].data(x), joint_now[i], joint_slices_[i].data(xdot));
  }
  if (ip.any() && !stepped) {
    if (prof) prof->enter(ModelPart::kInterference);
    compute_wakes(c, x, s, wind_body, air.density_kgpm3, ws);
    if (prof) prof->enter(ModelPart::kRotorAero);
  }

  for (std::size_t i = 0; i < rotors_.size(); ++i) {
    const TiltJointOutput& j = joint_now[i];
    const Mat3 R_body_hub = j.q_body_hub.toRotationMatrix();
    const Rotor& r = rotors_[i];
    const double azimuth = Rotor::read(rotor_slices_[i].data(x)).azimuth_rad;
    const int nb = r.params().blades, ne = r.element_count();
    const double sdir = static_cast<double>(static_cast<int>(r.params().direction));
    std::span<const Vec3> external;
    if (ip.propeller_propeller) {
      if (prof) prof->enter(ModelPart::kInterference);
      std::vector<Vec3>& ext = ws.rotor_external[i];
      bool any = false;
      if (stepped) {
        if (ws.rotor_grid_used[i]) {  // read the step's grid at each element
          const std::vector<Vec3>& at = ws.rotor_grid_at_elements[i];
          for (int b = 0; b < nb; ++b) {
            double u = std::fmod(azimuth + 2.0 * std::numbers::pi * b / nb, 2.0 * std::numbers::pi);
            if (u < 0.0) u += 2.0 * std::numbers::pi;
            u *= kGridAzimuths / (2.0 * std::numbers::pi);
            const int m0 = static_cast<int>(u) % kGridAzimuths, m1 = (m0 + 1) % kGridAzimuths;
            const double wm = u - std::floor(u);
            // Between the two grid azimuths, each already at the element's radius.
            const Vec3* a0 = &at[static_cast<std::size_t>(m0 * ne)];
            const Vec3* a1 = &at[static_cast<std::size_t>(m1 * ne)];
            for (int e = 0; e < ne; ++e) ext[static_cast<std::size_t>(b * ne + e)] = (1.0 - wm) * a0[e] + wm * a1[e];
          }
          any = true;
        }
      } else {
        std::fill(ext.begin(), ext.end(), Vec3::Zero());
        bool positions = false;
        for (std::size_t k = 0; k < rotors_.size(); ++k) {
          if (!wake_reaches(k, i, ws)) continue;
          if (!positions) {  // blade-element positions in body axes, once per rotor
            for (int b = 0; b < nb; ++b) {
              const double psi = azimuth + 2.0 * std::numbers::pi * b / nb;
              const Vec3 dir = R_body_hub * Vec3(std::cos(psi), -sdir * std::sin(psi), 0.0);
              for (int e = 0; e < ne; ++e) {
                ws.element_pos[static_cast<std::size_t>(b * ne + e)] =
                    j.hub_pos_body_m + r.params().elements[static_cast<std::size_t>(e)].r_m * dir;
              }
            }
            positions = true;
          }
          for (int q = 0; q < nb * ne; ++q) {
            const Vec3 v = ws.slipstreams[k].velocity_body(ws.element_pos[static_cast<std::size_t>(q)]);
            if (v.x() != 0.0 || v.y() != 0.0 || v.z() != 0.0) {
              ext[static_cast<std::size_t>(q)] += R_body_hub.transpose() * v;
              any = true;
            }
          }
        }
      }
      if (any) external = ext;
      if (prof) prof->enter(ModelPart::kRotorAero);
    }
    if (graded) {  // the gradient's wind at each element relative to the hub's, hub axes
      std::vector<Vec3>& ext = ws.rotor_external[i];
      if (external.empty()) std::fill(ext.begin(), ext.end(), Vec3::Zero());
      const Mat3 G_hub = R_body_hub.transpose() * G_body * R_body_hub;
      for (int b = 0; b < nb; ++b) {
        const double psi = azimuth + 2.0 * std::numbers::pi * b / nb;
        const Vec3 g = G_hub * Vec3(std::cos(psi), -sdir * std::sin(psi), 0.0);  // per metre of radius
        for (int e = 0; e < ne; ++e) {
          ext[static_cast<std::size_t>(b * ne + e)] += r.params().elements[static_cast<std::size_t>(e)].r_m * g;
        }
      }
      external = ext;
    }
    Vec3 wind_hub_body = graded ? Vec3(wind_body + G_body * j.hub_pos_body_m) : wind_body;
    if (field) {  // the field at the hub, and at each element relative to the hub's, hub axes
      const Vec3 hub_ned = s.pos_ned_m + R_ned_body * j.hub_pos_body_m;
      const Vec3 field_hub_ned = field.wind_ned_mps(hub_ned);
      wind_hub_body += R_ned_body.transpose() * (field_hub_ned - field_cg_ned);
      std::vector<Vec3>& ext = ws.rotor_external[i];
      if (external.empty()) std::fill(ext.begin(), ext.end(), Vec3::Zero());
      const Mat3 R_hub_ned = (R_ned_body * R_body_hub).transpose();
      // Read every half cell along the blade, from the hub to the tip (at most
      // kMaxBladeFieldReads), and linearly between: the field varies on the scale of its cells.
      const double tip_m = r.params().elements.back().r_m;
      const int reads = std::clamp(static_cast<int>(std::ceil(2.0 * tip_m / field.field->params().spacing_m)) + 1, 2,
                                   kMaxBladeFieldReads);
      std::array<Vec3, kMaxBladeFieldReads> along;
      for (int b = 0; b < nb; ++b) {
        const double psi = azimuth + 2.0 * std::numbers::pi * b / nb;
        const Vec3 dir_ned = R_ned_body * (R_body_hub * Vec3(std::cos(psi), -sdir * std::sin(psi), 0.0));
        along[0] = Vec3::Zero();  // the hub's own
        for (int k = 1; k < reads; ++k) {
          along[static_cast<std::size_t>(k)] =
              R_hub_ned * (field.wind_ned_mps(hub_ned + (tip_m * k / (reads - 1)) * dir_ned) - field_hub_ned);
        }
        for (int e = 0; e < ne; ++e) {
          const double u = std::clamp(r.params().elements[static_cast<std::size_t>(e)].r_m / tip_m, 0.0, 1.0) * (reads - 1);
          const int k0 = std::min(static_cast<int>(u), reads - 2);
          const double w = u - k0;
          ext[static_cast<std::size_t>(b * ne + e)] +=
              (1.0 - w) * along[static_cast<std::size_t>(k0)] + w * along[static_cast<std::size_t>(k0 + 1)];
        }
      }
      external = ext;
    }
    const Vec3 vel_hub_body = s.vel_body_mps + s.omega_body_radps.cross(j.hub_pos_body_m) +
                              j.hub_vel_rel_body_mps - wind_hub_body;
    RotorInput in;
    in.omega_radps = governed ? c.rotor_speed_radps[i] : rotor_speed_radps(c, x, static_cast<int>(i));
    in.collective_rad = c.rotor_collective_rad[i];
    in.vel_hub_mps = R_body_hub.transpose() * vel_hub_body;
    in.omega_hub_radps = R_body_hub.transpose() * (s.omega_body_radps + j.hub_omega_rel_body_radps);
    in.density_kgpm3 = air.density_kgpm3;
    in.speed_of_sound_mps = air.speed_of_sound_mps;
    in.viscosity_pas = air.dynamic_viscosity_pas;
    in.vel_external_hub_mps = external;
    if (params_.ground_effect.rotors != RotorGroundEffect::kOff) {
      // The hub's height over the ground plane and its shaft's downstream axis from the
      // downward vertical (ground_effect.h).
      const double hub_z_ned = s.pos_ned_m.z() + R_ned_body.row(2).dot(j.hub_pos_body_m);
      const double cos_tilt = R_ned_body.row(2).dot(R_body_hub.col(2));
      const double induced = r.induced_velocity_mps(Rotor::read(rotor_slices_[i].data(x)), in.omega_radps, 0.0, 0.0);
      in.ground_inflow_factor = rotor_ground_inflow_factor(
          params_.ground_effect.rotors, env.ground_z_ned_m - hub_z_ned, r.params().radius_m, cos_tilt,
          std::hypot(in.vel_hub_mps.x(), in.vel_hub_mps.y()), std::abs(induced));
    }
    ws.rotor_ground_factor[i] = in.ground_inflow_factor;
    RotorOutput o;
    r.evaluate(in, rotor_slices_[i].data(x), o, rotor_slices_[i].data(xdot));
    ws.rotor_thrust_n[i] = -o.force_hub_n.z();
    ws.rotor_torque_nm[i] = o.torque_nm;
    const Vec3 f = R_body_hub * o.force_hub_n;
    loads.rotors.force_body_n += f;
    loads.rotors.moment_body_nm += R_body_hub * o.moment_hub_nm + j.hub_pos_body_m.cross(f);
  }
  // The powertrain: the drives against the rotors' torques, the pack on the bus; the body
  // feels each rotor's spin-up (aircraft.h, "Rotor speed").
  if (powertrain_) {
    const std::size_t n = static_cast<std::size_t>(powertrain_slice_.size);
    const std::span<double> dp(powertrain_slice_.data(xdot), n);
    if (governed) {
      std::fill(dp.begin(), dp.end(), 0.0);
    } else {
      const bool throttle = powertrain_->params().command == DriveCommandKind::kThrottle;
      powertrain_->evaluate(throttle ? c.rotor_throttle : c.rotor_speed_radps, ws.rotor_torque_nm, ws.powertrain_faults,
                            std::span<const double>(powertrain_slice_.data(x), n), ws.powertrain_out, dp);
      for (std::size_t i = 0; i < rotors_.size(); ++i) {
        const double sdir = static_cast<double>(static_cast<int>(rotors_[i].params().direction));
        const double spin_up_nm = sdir * powertrain_->drive(static_cast<int>(i)).shaft_inertia_kgm2() *
                                  dp[i * static_cast<std::size_t>(ElectricDrive::state_size())];
        loads.rotors.moment_body_nm += joint_now[i].q_body_hub.toRotationMatrix().col(2) * spin_up_nm;
      }
    }
  }
  // The wakes at the lifting surfaces' control points.
  // With the ground image on (the stepped simulation near the ground), prepare_step added
  // its velocities to the wakes' (or wrote them alone).
  std::span<const Vec3> lattice_external;
  if (lattice_ && (ip.propeller_wing || ip.propeller_tail)) {
    if (!stepped) {
      if (prof) prof->enter(ModelPart::kInterference);
      lattice_wake_velocities(ws);
    }
    lattice_external = ws.lattice_external;
  } else if (lattice_ && stepped && ws.wing_image_weight > 0.0) {
    lattice_external = ws.lattice_external;
  }
  // The gradient's wind at each control point goes to the lattice as its own input
  // (vortex_lattice.h: nine precomputed columns, not the n x n external part); a field's is
  // read at each control point, or held from the step's start (prepare_turbulence_step).
  if (lattice_ && field) {
    const auto& panels = lattice_->panels();
    for (std::size_t q = 0; q < panels.size(); ++q) {
      ws.lattice_air[q] = ws.lattice_field_held ? ws.lattice_field[q]
                                                : Vec3(R_ned_body.transpose() *
                                                       (field.wind_ned_mps(s.pos_ned_m + R_ned_body * panels[q].control_point) -
                                                        field_cg_ned));
      if (!lattice_external.empty()) ws.lattice_air[q] += lattice_external[q];
    }
    lattice_external = ws.lattice_air;
  }
  if (lattice_) {
    if (prof) prof->enter(ModelPart::kLattice);
    VortexLatticeInput in;
    in.vel_air_body_mps = vel_air_body;
    in.omega_body_radps = s.omega_body_radps;
    in.density_kgpm3 = air.density_kgpm3;
    in.speed_of_sound_mps = air.speed_of_sound_mps;
    in.deflection_rad = c.deflection_rad;
    in.vel_external_body_mps = lattice_external;
    if (graded) in.wind_gradient_body_per_s = G_body;
    lattice_->evaluate(in, ws.lattice, ws.lattice_out);
    loads.surfaces.force_body_n = ws.lattice_out.force_body_n;
    loads.surfaces.moment_body_nm = ws.lattice_out.moment_body_nm;
  }
  if (prof) prof->enter(ModelPart::kModelSolution);
  for (const Fuselage& f : fuselages_) {
    FuselageOutput o;
    f.evaluate(vel_air_body, air.density_kgpm3, o);
    loads.fuselage.force_body_n += o.force_body_n;
    loads.fuselage.moment_body_nm += o.moment_body_nm;
  }
  {
    LandingGearOutput g;
    gear_.evaluate(s, env.ground_z_ned_m, g);
    loads.gear.force_body_n = g.force_body_n;
    loads.gear.moment_body_nm = g.moment_body_nm;
    loads.weight_on_wheels = g.weight_on_wheels;
  }
  body_.derivative(body_slice_.data(x), loads.total(), Vec3(0.0, 0.0, kGravity_mps2),
                   body_slice_.data(xdot));
  ws.loads = loads;
  if (loads_out) *loads_out = loads;
}

ActuatorLayout actuator_layout(const AircraftParams& params) {
  ActuatorLayout l;
  l.aircraft_name = params.name;
  l.limits = params.command_limits;
  for (const RotorMount& m : params.rotors) l.rotor_names.push_back(m.name);
  for (const LiftingSurfaceParams& s : params.surfaces) {
    for (const ControlSurfaceParams& c : s.controls) l.surface_names.push_back(c.name);
  }
  return l;
}

}  // namespace evtol
