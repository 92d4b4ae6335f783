// The flight-control stub's library: the mixer against the aircraft model (each axis
// command moves the aircraft the way it says, and only that way), the estimator
// against truth, the mission and config checks.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "flight_control_stub/controller_config.h"
#include "flight_control_stub/flight_controller.h"
#include "flight_control_stub/mission.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/analysis/averaged_dynamics.h"
#include "sim_core/analysis/trim.h"
#include "sim_core/config/config_node.h"
#include "sim_core/math/units.h"
#include "sim_core/sim/simulation.h"
#include "support/data_file.h"

namespace evtol::fcs {
namespace {

ControllerConfig paper_config() {
  return load_controller_config(test::source_path("config/controllers/paper_evtol_stub.yaml"));
}

// Azimuth-averaged body angular accelerations (p, q, r dot) and vertical acceleration
// after adding `collective` per rotor, `tilt` per rotor and `deflection` per surface
// to a trim.
Eigen::Vector4d response(const Aircraft& a, const TrimResult& t, const std::vector<double>& collective,
                         const std::vector<double>& tilt, const std::vector<double>& deflection) {
  AircraftControls c = t.controls;
  for (std::size_t i = 0; i < collective.size(); ++i) c.rotor_collective_rad[i] += collective[i];
  for (std::size_t i = 0; i < tilt.size(); ++i) c.tilt_cmd_rad[i] += tilt[i];
  for (std::size_t i = 0; i < deflection.size(); ++i) c.deflection_rad[i] += deflection[i];
  auto ws = a.make_workspace();
  const RigidBodyState s = RigidBody::read(a.body_slice().data(t.state));
  const AveragedDynamics d = averaged_dynamics(a, c, s, ws);  // joints at their commands
  return Eigen::Vector4d(d.accel[3], d.accel[4], d.accel[5], d.accel[2]);
}

TrimResult trim_at(const Aircraft& a, double v) {
  TrimRequest r;
  r.airspeed_mps = v;
  r.altitude_m = 100.0;
  r.tilt_rad = a.params().scheduled_tilt_rad(v);
  r.rotor_speed_radps = 100.0;
  const TrimResult t = trim_level_flight(a, r);
  EXPECT_TRUE(t.converged);
  return t;
}

TEST(FlightControllerMixer, EachRotorAxisMovesOnlyItsAxisInHover) {
  const ControllerConfig c = paper_config();
  const Aircraft a(load_aircraft_file(c.aircraft_file));
  const TrimResult t = trim_at(a, 0.0);
  const double d = deg_to_rad(1.0);
  const Eigen::Vector4d base = response(a, t, {}, {}, {});
  for (int axis = 0; axis < 3; ++axis) {  // roll, pitch, yaw
    std::vector<double> coll;
    for (const MixerAxes& m : c.rotor_mix) coll.push_back(d * (axis == 0 ? m.roll : axis == 1 ? m.pitch : m.yaw));
    const Eigen::Vector4d r = response(a, t, coll, {}, {}) - base;
    std::printf("  axis %d: pdot %.4f qdot %.4f rdot %.4f rad/s^2, wdot %.4f m/s^2\n", axis, r[0], r[1], r[2], r[3]);
    EXPECT_GT(r[axis], 0.0) << "a positive axis command accelerates that axis positively";
    // Cross-coupling in moments (I * accel): the allocation assumes torque proportional
    // to thrust, which holds to about 20 % for the yaw axis.
    const Eigen::Vector3d inertia(a.params().body.inertia_body_kgm2(0, 0), a.params().body.inertia_body_kgm2(1, 1),
                                  a.params().body.inertia_body_kgm2(2, 2));
    for (int other = 0; other < 3; ++other) {
      if (other != axis) {
        EXPECT_LT(inertia[other] * std::abs(r[other]), 0.25 * inertia[axis] * std::abs(r[axis]))
            << "axis " << axis << " -> " << other;
      }
    }
    EXPECT_LT(std::abs(r[3]), 0.05) << "no change of total thrust";
  }
  // Differential tilt for yaw: nose right, little roll or pitch.
  std::vector<double> tilt;
  for (double k : c.rotor_yaw_tilt) tilt.push_back(d * k);
  const Eigen::Vector4d r = response(a, t, {}, tilt, {}) - base;
  std::printf("  yaw tilt: pdot %.4f qdot %.4f rdot %.4f\n", r[0], r[1], r[2]);
  EXPECT_GT(r[2], 0.0);
  EXPECT_LT(std::abs(r[0]), 0.2 * r[2]);
}

TEST(FlightControllerMixer, SurfaceAxesAtCruise) {
  const ControllerConfig c = paper_config();
  const Aircraft a(load_aircraft_file(c.aircraft_file));
  const TrimResult t = trim_at(a, 80.0);
  const double d = deg_to_rad(1.0);
  const Eigen::Vector4d base = response(a, t, {}, {}, {});
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> defl;
    for (const MixerAxes& m : c.surface_mix) defl.push_back(d * (axis == 0 ? m.roll : axis == 1 ? -m.pitch : m.yaw));
    const Eigen::Vector4d r = response(a, t, {}, {}, defl) - base;
    std::printf("  surfaces axis %d: pdot %.4f qdot %.4f rdot %.4f rad/s^2\n", axis, r[0], r[1], r[2]);
    // The surfaces' pitch axis is the trim's pitch control: + is nose up, deflection -1.
    EXPECT_GT(axis == 1 ? -r[1] : r[axis], 0.0) << "axis " << axis;
  }
}

}  // namespace
}  // namespace evtol::fcs
