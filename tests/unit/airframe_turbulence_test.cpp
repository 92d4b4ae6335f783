// MIL-F-8785C turbulence applied to the aircraft (sim_core/environment/airframe_turbulence.h):
// the point model's samples as a wind at the centre of gravity in the track's axes and its
// angular components as the wind's gradient over the airframe, read by every blade element
// and lattice control point; the scenario's `turbulence:` block; bit-identical repeats.

#include "sim_core/environment/airframe_turbulence.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/analysis/trim.h"
#include "sim_core/sim/scenario.h"
#include "sim_core/math/units.h"
#include "sim_core/sim/simulation.h"
#include "support/config_error.h"
#include "support/scenario_variant.h"

namespace evtol {
namespace {

AirframeTurbulenceParams moderate(std::uint64_t seed) {
  AirframeTurbulenceParams p;
  p.level = TurbulenceLevel::kModerate;
  p.wing_span_m = 12.0;
  p.seed = seed;
  return p;
}

// Flying east, the point model's u is the east wind, v the south wind (y = z x x), w down;
// the gradient carries q_g = dw/dx along the track, p_g = dw/dy across it and
// r_g = -dv/dx. In a hover, the heading sets the axes.
TEST(AirframeTurbulence, TheSamplesLieInTheTracksAxes) {
  AirframeTurbulence east(moderate(3));
  for (int k = 0; k < 500; ++k) {
    const TurbulentAir& a = east.step(0.005, 100.0, Vec3(0.0, 50.0, 0.0), 0.3);  // heading 0.3 rad, drifting
    const TurbulenceSample& t = a.sample;
    const double track = std::atan2(50.0 + 2.0 * std::sin(0.3), 2.0 * std::cos(0.3));  // min speed along the heading
    const double c = std::cos(track), s = std::sin(track);
    EXPECT_NEAR(a.wind_ned_mps.x(), c * t.velocity_mps.x() - s * t.velocity_mps.y(), 1e-12);
    EXPECT_NEAR(a.wind_ned_mps.y(), s * t.velocity_mps.x() + c * t.velocity_mps.y(), 1e-12);
    EXPECT_EQ(a.wind_ned_mps.z(), t.velocity_mps.z());
    const Vec3 along(c, s, 0.0), across(-s, c, 0.0);
    const Mat3& G = a.gradient_ned_per_s;
    EXPECT_NEAR((G * along).z(), t.rate_radps.y(), 1e-15);                // q_g = dw/dx
    EXPECT_NEAR((G * across).z(), t.rate_radps.x(), 1e-15);               // p_g = dw/dy
    EXPECT_NEAR(across.dot(G * along), -t.rate_radps.z(), 1e-15);         // r_g = -dv/dx
    EXPECT_NEAR(along.dot(G * along), 0.0, 1e-15);                        // no du/dx
    EXPECT_NEAR((G * Vec3::UnitZ()).norm(), 0.0, 1e-15);                  // nothing varies with height
  }
  EXPECT_NEAR(east.air().scales.sigma_w_mps, 0.1 * 30.0 * 1852.0 / 3600.0, 1e-9);  // 8785C: 0.1 W20 at low altitude
  AirframeTurbulence hover(moderate(3));
  const TurbulentAir& h = hover.step(0.005, 10.0, Vec3::Zero(), kPi / 2.0);
  EXPECT_NEAR(h.wind_ned_mps.y(), h.sample.velocity_mps.x(), 1e-12);  // heading east: u is the east wind
  EXPECT_TRUE(h.wind_ned_mps.allFinite());
}

TEST(AirframeTurbulence, BadParametersAreNamed) {
  AirframeTurbulenceParams p = moderate(1);
  p.wing_span_m = 0.0;
  EXPECT_THROW({ AirframeTurbulence t(p); }, std::invalid_argument);
  p = moderate(1);
  p.wind_at_20ft_mps = -1.0;
  try {
    AirframeTurbulence t(p);
    ADD_FAILURE() << "a negative W20 was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wind_20ft_mps"), std::string::npos) << e.what();
  }
}

// The gradient reaches each element where it is. A wind w = q_g x moves the air at every
// point as a body pitch rate q = q_g does in its z-component (-(omega x r).z = q x), and
// w = p_g y as a roll rate p = -p_g; they differ in the rate's other components (q z and
// -p z at the points' heights). Where those vanish, the loads must change alike:
// - the surfaces at 60 m/s in pitch (the wing and V-tail lie near the centre of
//   gravity's height; in roll the V-tail's z makes the rate's sideways part count);
// - the rotors in a hover, in pitch and roll: the blade elements lie in the discs' plane
//   about their hubs (a propeller's vertical disc would feel q z across it instead).
// Within 5 % of the change the rate makes, element by element summed.
TEST(AirframeTurbulence, AWindGradientLoadsTheAircraftAsTheEquivalentRate) {
  const Aircraft a(load_aircraft_file(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/paper_evtol.yaml"));
  struct Case {
    const char* name;
    int row, col, axis;
    double rate_sign;
    double speed_mps;
    bool rotors;  // else the surfaces
  };
  const double g = 0.05;  // 1/s
  for (const Case& c : {Case{"q_g = dw/dx at 60 m/s", 2, 0, 1, +1.0, 60.0, false},
                        Case{"q_g = dw/dx in a hover", 2, 0, 1, +1.0, 0.0, true},
                        Case{"p_g = dw/dy in a hover", 2, 1, 0, -1.0, 0.0, true}}) {
    TrimRequest r;
    r.airspeed_mps = c.speed_mps;
    r.altitude_m = 500.0;
    r.tilt_rad = a.params().scheduled_tilt_rad(c.speed_mps);
    r.rotor_speed_radps = 100.0;
    const TrimResult t = trim_level_flight(a, r);
    ASSERT_TRUE(t.converged) << c.name;
    const RigidBodyState b = RigidBody::read(a.body_slice().data(t.state));
    const Mat3 R = b.q_ned_body.normalized().toRotationMatrix();
    auto moment = [&](const Mat3& G_body, const Vec3& omega) {
      StateVector x = t.state;
      RigidBodyState s = b;
      s.omega_body_radps = omega;
      RigidBody::write(s, a.body_slice().data(x));
      Environment env;
      env.wind_gradient_ned_per_s = R * G_body * R.transpose();
      auto ws = a.make_workspace();
      StateVector xd = StateVector::Zero(a.state_size());
      AircraftLoads l;
      a.derivative(t.controls, env, x, xd, ws, &l);
      return (c.rotors ? l.rotors.moment_body_nm : l.surfaces.moment_body_nm)[c.axis];
    };
    Mat3 G = Mat3::Zero();
    G(c.row, c.col) = g;
    Vec3 omega = Vec3::Zero();
    omega[c.axis] = c.rate_sign * g;
    const double still = moment(Mat3::Zero(), Vec3::Zero());
    const double d_field = moment(G, Vec3::Zero()) - still, d_rate = moment(Mat3::Zero(), omega) - still;
    std::printf("  %s: %s moment change %+.1f N m in the field, %+.1f N m at the rate\n", c.name,
                c.rotors ? "rotors'" : "surfaces'", d_field, d_rate);
    EXPECT_GT(std::abs(d_rate), 10.0) << c.name;
    EXPECT_NEAR(d_field, d_rate, 0.05 * std::abs(d_rate)) << c.name;
  }
}

const std::string kTurbulenceBlock =
    "turbulence: {model: dryden, level: moderate, seed: 11}\n"
    "  temperature_offset_k";

// The paper's cruise at 80 m/s in moderate turbulence, the controls held for 4 s: the same
// seed flies the same air bit for bit; another seed other air; the air-data truth sees the
// turbulence (in the first frame, before the aircraft responds, the angle of attack moves
// by atan(w / V) of the turbulence's wind w along body z).
TEST(AirframeTurbulence, TheScenariosTurbulenceIsSeededAndRepeatsBitForBit) {
  const std::string file = test::scenario_variant("paper_cruise.yaml", "temperature_offset_k", kTurbulenceBlock);
  const Scenario sc = load_scenario_file(file);
  ASSERT_TRUE(sc.turbulence.has_value());
  EXPECT_EQ(sc.turbulence->seed, 11u);
  EXPECT_EQ(sc.turbulence->level, TurbulenceLevel::kModerate);
  Simulation one(sc), two(sc);
  Scenario other_seed = sc;
  other_seed.turbulence->seed = 12;
  Simulation other(other_seed);
  Simulation still(load_scenario_file(std::string(EVTOL_SOURCE_DIR) + "/config/scenarios/paper_cruise.yaml"));
  double alpha_jump = 0.0, alpha_air = 0.0, differs = 0.0;
  for (int k = 0; k < 200; ++k) {
    one.step_frame();
    two.step_frame();
    other.step_frame();
    still.step_frame();
    ASSERT_EQ(one.truth().pos_ned_m, two.truth().pos_ned_m) << "frame " << k;
    ASSERT_EQ(one.truth().omega_body_radps, two.truth().omega_body_radps) << "frame " << k;
    differs = std::max(differs, (one.truth().omega_body_radps - other.truth().omega_body_radps).norm());
    if (k == 0) {  // the first frame: the aircraft has not yet responded
      const Vec3 w_body = one.truth().q_ned_body.conjugate() * one.turbulent_air().wind_ned_mps;
      alpha_jump = one.truth().angle_of_attack_rad - still.truth().angle_of_attack_rad;
      alpha_air = -std::atan(w_body.z() / one.truth().true_airspeed_mps);
    }
  }
  EXPECT_GT(differs, 1e-3);
  std::printf("  first frame: angle of attack %+.2f deg off the still-air flight's; the turbulence's wind alone %+.2f deg\n",
              alpha_jump * 180.0 / kPi, alpha_air * 180.0 / kPi);
  EXPECT_GT(std::abs(alpha_air), 0.1 * kPi / 180.0);
  EXPECT_NEAR(alpha_jump, alpha_air, 0.1 * std::abs(alpha_air));
  // A restart flies the same air again.
  one.reset();
  for (int k = 0; k < 50; ++k) one.step_frame();
  Simulation fresh(sc);
  for (int k = 0; k < 50; ++k) fresh.step_frame();
  EXPECT_EQ(one.truth().pos_ned_m, fresh.truth().pos_ned_m);
}

TEST(AirframeTurbulence, TheScenariosBlockRefusesWhatIsNotTurbulence) {
  auto error = [](const std::string& block) {
    return test::config_error_of([&] {
      load_scenario_file(test::scenario_variant("paper_cruise.yaml", "temperature_offset_k", block + "\n  temperature_offset_k"));
    });
  };
  EXPECT_NE(error("turbulence: {model: dryden, level: strong, seed: 1}").find("light"), std::string::npos);
  EXPECT_NE(error("turbulence: {model: dryden, level: light}").find("seed"), std::string::npos);
  EXPECT_NE(error("turbulence: {model: karman, level: light, seed: 1}").find("von_karman"), std::string::npos);
  EXPECT_NE(error("turbulence: {model: dryden, level: light, seed: 1, wind_20ft_mps: -3}").find("wind_20ft_mps"),
            std::string::npos);
  EXPECT_NE(error("turbulence: {model: dryden, level: light, seed: 1, sigma: 3}").find("sigma"), std::string::npos);
}

}  // namespace
}  // namespace evtol
