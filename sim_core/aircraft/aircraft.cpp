#include "sim_core/aircraft/aircraft.h"

#include <algorithm>
#include <span>
#include <stdexcept>

#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/interpolation.h"
#include "sim_core/math/units.h"

namespace evtol {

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
  if (!params_.surfaces.empty()) lattice_ = std::make_unique<VortexLattice>(params_.surfaces);
  for (const FuselageParams& f : params_.fuselages) fuselages_.emplace_back(f);
  for (const Rotor& r : rotors_) solidity_.push_back(r.params().solidity());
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
  for (const Rotor& r : rotors_) {
    w.rotor_external.emplace_back(static_cast<std::size_t>(r.params().blades * r.element_count()), Vec3::Zero());
  }
  if (lattice_) {
    w.lattice = lattice_->make_workspace();
    w.lattice_out = lattice_->make_output();
  }
  return w;
}

AircraftControls Aircraft::make_controls() const {
  AircraftControls c;
  c.rotor_speed_radps.assign(rotors_.size(), 0.0);
  c.rotor_collective_rad.assign(rotors_.size(), 0.0);
  c.tilt_cmd_rad.assign(joints_.size(), 0.0);
  c.deflection_rad.assign(static_cast<std::size_t>(control_surface_count()), 0.0);
  return c;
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
  const Vec3 wind_body = R_ned_body.transpose() * env.wind_ned_mps;
  const Vec3 vel_air_body = wind_body - s.vel_body_mps;  // air relative to the CG
  AircraftLoads loads;
  if (ws.rotor_thrust_n.size() != rotors_.size() || ws.joints.size() != rotors_.size()) {
    throw std::invalid_argument("aircraft '" + params_.name + "': workspace made for another aircraft");
  }
  DerivativeProfiler* const prof = ws.profiler;
  if (prof) prof->enter(ModelPart::kRotorAero);

  const InterferenceParams& ip = params_.interference;
  // Pass 1: joints and hub kinematics; each rotor's wake from its inflow state.
  for (std::size_t i = 0; i < rotors_.size(); ++i) {
    TiltJointOutput& j = ws.joints[i];
    joints_[i].evaluate({c.tilt_cmd_rad[i], 0.0}, joint_slices_[i].data(x), j, joint_slices_[i].data(xdot));
    if (!ip.any()) continue;
    const Mat3 R_body_hub = j.q_body_hub.toRotationMatrix();
    const Vec3 vel_hub_body = s.vel_body_mps + s.omega_body_radps.cross(j.hub_pos_body_m) +
                              j.hub_vel_rel_body_mps - wind_body;
    const Rotor& r = rotors_[i];
    const double omega = c.rotor_speed_radps[i];
    SlipstreamInput in;
    in.hub_body_m = j.hub_pos_body_m;
    in.normal_body = R_body_hub.col(2);
    const double spin = static_cast<double>(static_cast<int>(r.params().direction));
    in.spin_body = -spin * R_body_hub.col(2);  // the rotor's angular velocity is -s Omega z_hub
    in.vel_air_hub_body_mps = -vel_hub_body;
    in.induced_mps = std::max(0.0, r.induced_velocity_mps(Rotor::read(rotor_slices_[i].data(x)), omega, 0.0, 0.0));
    in.density_kgpm3 = air.density_kgpm3;
    in.radius_m = r.params().radius_m;
    in.torque_nm = slipstream_torque_estimate(in.induced_mps, in.vel_air_hub_body_mps, in.normal_body, omega,
                                              in.radius_m, solidity_[i], air.density_kgpm3,
                                              ip.slipstream.profile_drag_coefficient);
    if (ip.has_correction) {  // paper 4.4: VPM-fitted factors over the transition state
      double mu, alpha_s;
      rotor_flow_angles(in.vel_air_hub_body_mps, in.normal_body, omega * in.radius_m, mu, alpha_s);
      ip.correction.lookup(joint_slices_[i].data(x)[0], mu, alpha_s, in.axial_scale, in.tangential_scale);
    }
    ws.slipstreams[i] = Slipstream(slipstream_model_, in);
  }
  // Pass 2: the wakes at the other rotors' blade elements, then the rotors.
  for (std::size_t i = 0; i < rotors_.size(); ++i) {
    const TiltJointOutput& j = ws.joints[i];
    const Mat3 R_body_hub = j.q_body_hub.toRotationMatrix();
    const Rotor& r = rotors_[i];
    std::span<const Vec3> external;
    if (ip.propeller_propeller) {
      if (prof) prof->enter(ModelPart::kInterference);
      std::vector<Vec3>& ext = ws.rotor_external[i];
      std::fill(ext.begin(), ext.end(), Vec3::Zero());
      bool any = false;
      const double azimuth = Rotor::read(rotor_slices_[i].data(x)).azimuth_rad;
      for (std::size_t k = 0; k < rotors_.size(); ++k) {
        const Slipstream& w = ws.slipstreams[k];
        if (k == i || !w.active()) continue;
        double xh, rh;  // does the wake reach this disc at all?
        w.wake_coordinates(j.hub_pos_body_m, xh, rh);
        const double R = r.params().radius_m;
        if (xh < -R || rh > w.reach_m(std::max(0.0, xh + R)) + R) continue;
        const int ne = r.element_count();
        for (int b = 0; b < r.params().blades; ++b) {
          for (int e = 0; e < ne; ++e) {
            const Vec3 p = j.hub_pos_body_m + R_body_hub * r.element_position_hub(b, e, azimuth);
            const Vec3 v = w.velocity_body(p);
            if (v.x() != 0.0 || v.y() != 0.0 || v.z() != 0.0) {
              ext[static_cast<std::size_t>(b * ne + e)] += R_body_hub.transpose() * v;
              any = true;
            }
          }
        }
      }
      if (any) external = ext;
      if (prof) prof->enter(ModelPart::kRotorAero);
    }
    const Vec3 vel_hub_body = s.vel_body_mps + s.omega_body_radps.cross(j.hub_pos_body_m) +
                              j.hub_vel_rel_body_mps - wind_body;
    RotorInput in;
    in.omega_radps = c.rotor_speed_radps[i];
    in.collective_rad = c.rotor_collective_rad[i];
    in.vel_hub_mps = R_body_hub.transpose() * vel_hub_body;
    in.omega_hub_radps = R_body_hub.transpose() * (s.omega_body_radps + j.hub_omega_rel_body_radps);
    in.density_kgpm3 = air.density_kgpm3;
    in.speed_of_sound_mps = air.speed_of_sound_mps;
    in.vel_external_hub_mps = external;
    RotorOutput o;
    r.evaluate(in, rotor_slices_[i].data(x), o, rotor_slices_[i].data(xdot));
    ws.rotor_thrust_n[i] = -o.force_hub_n.z();
    const Vec3 f = R_body_hub * o.force_hub_n;
    loads.rotors.force_body_n += f;
    loads.rotors.moment_body_nm += R_body_hub * o.moment_hub_nm + j.hub_pos_body_m.cross(f);
  }
  // The wakes at the lifting surfaces' control points.
  std::span<const Vec3> lattice_external;
  if (lattice_ && (ip.propeller_wing || ip.propeller_tail)) {
    if (prof) prof->enter(ModelPart::kInterference);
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
    lattice_external = ws.lattice_external;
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
  if (loads_out) *loads_out = loads;
}

}  // namespace evtol
