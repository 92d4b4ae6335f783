#include "sim_core/components/electric_drive.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sim_core/config/motor_config.h"
#include "sim_core/math/units.h"
#include "support/config_error.h"

namespace evtol {
namespace {

const std::filesystem::path kMotors = std::filesystem::path(EVTOL_SOURCE_DIR) / "config" / "motors";
const std::string kEmrax = (kMotors / "emrax_268_hv.yaml").string();

// EMRAX manual v5.4 (5 March 2020), config/motors/emrax_268_hv.yaml: [T] the EMRAX 268
// Technical Data Table (High Voltage), [L] the Letrika dynamometer test of p. 24
// ("EMRAX 268 400Nm 400Vdc", 9.19.2014). Rows of [L]: rpm, Nm, kW, A rms, ETA_M, ETA_ECU.
struct LetrikaPoint {
  double rpm, torque_nm, pmech_kw, current_arms, eta_m, eta_ecu;
};
constexpr LetrikaPoint kLetrika1{2147, 158.70, 35.676, 80.28, 0.980, 0.980};
constexpr LetrikaPoint kLetrika2{2101, 186.34, 41.005, 94.11, 0.979, 0.979};
const double kArmsPerDcAmp = 1.0 / std::sqrt(1.5);  // i = sqrt(3/2) I_rms (the DC equivalent)

// The test aircraft's drive: the EMRAX 268 HV through a 3:1 gearbox (the ratio the report
// proposes for the paper's rotor: 955 rpm hover -> 2865 rpm, 172 Nm), the inverter's
// efficiency [L]'s ETA_ECU, a rotor of 30 kg m^2 (a test value: every check below is
// relative to the shaft inertia it gives).
ElectricDriveParams emrax_drive(DriveCommandKind kind) {
  return {.motor = load_motor_file(kEmrax), .gear_ratio = 3.0, .gear_efficiency = 0.97, .drive_efficiency = 0.979,
          .max_modulation = 0.95, .drive_max_current_a = 400.0, .speed_bandwidth_radps = 20.0,
          .rotor_inertia_kgm2 = 30.0, .regenerative = false, .command = kind};
}

constexpr double kBusV = 700.0;
constexpr double kHoverRadps = 100.0, kHoverTorqueNm = 500.0;  // the paper's rotor in hover

// A fixed-step RK4 over the drive's two states; the input may depend on time and speed.
using InputAt = std::function<DriveInput(double t_s, double w_radps)>;
struct DriveRk4 {
  const ElectricDrive& drive;
  InputAt input;
  std::array<double, 2> x{};
  double t = 0.0;
  std::array<double, 2> rate(double tt, const std::array<double, 2>& xx) const {
    DriveOutput o;
    std::array<double, 2> d{};
    drive.evaluate(input(tt, xx[0]), xx, o, d);
    return d;
  }
  void step(double h) {
    const auto k1 = rate(t, x);
    const auto k2 = rate(t + h / 2, {x[0] + h / 2 * k1[0], x[1] + h / 2 * k1[1]});
    const auto k3 = rate(t + h / 2, {x[0] + h / 2 * k2[0], x[1] + h / 2 * k2[1]});
    const auto k4 = rate(t + h, {x[0] + h * k3[0], x[1] + h * k3[1]});
    for (int k = 0; k < 2; ++k) x[k] += h / 6 * (k1[k] + 2 * k2[k] + 2 * k3[k] + k4[k]);
    t += h;
  }
};
constexpr double kStepS = 0.005;

// A speed [rad/s] or a duty (the drive's command kind) against a load torque, at kBusV.
DriveInput drive_input(double command, double load_nm) {
  return {.command = command, .load_torque_nm = load_nm, .bus_voltage_v = kBusV};
}

DriveOutput eval(const ElectricDrive& d, const DriveInput& in, double w, double integral,
                 std::array<double, 2>* xdot = nullptr) {
  DriveOutput o;
  std::array<double, 2> x{w, integral}, dx{};
  d.evaluate(in, x, o, dx);
  if (xdot) *xdot = dx;
  return o;
}

// ---- the motor file ------------------------------------------------------------------

TEST(MotorConfig, ShippedEmraxIsTheDatasheetInDcEquivalentUnits) {
  const MotorParams m = load_motor_file(kEmrax);
  // [T]: Ke 0.126 Vrms/rpm line to line, 22.9 mOhm per phase, 250 A rms for 2 min, 0.0922 kg m^2.
  EXPECT_NEAR(m.kt_nm_per_a, std::sqrt(2.0) * 0.126 / rpm_to_radps(1.0), 1e-4);
  EXPECT_NEAR(m.resistance_ohm, 2 * 0.0229, 1e-12);
  EXPECT_NEAR(m.max_current_a, std::sqrt(1.5) * 250.0, 0.05);
  EXPECT_DOUBLE_EQ(m.inertia_kgm2, 0.0922);
  EXPECT_NEAR(m.no_load_speed_radps, rpm_to_radps(2147.0), 1e-12);
  EXPECT_FALSE(m.source.empty());
}

TEST(MotorConfig, AllShippedMotorsBuildADrive) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(kMotors)) {
    SCOPED_TRACE(f.path().string());
    ElectricDriveParams p = emrax_drive(DriveCommandKind::kSpeed);
    p.motor = load_motor_file(f.path().string());
    EXPECT_NO_THROW(ElectricDrive{p});
    ++n;
  }
  EXPECT_GE(n, 1);
}

std::string motor_variant(const std::string& from, const std::string& to) {
  std::ifstream in(kEmrax);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const auto dir = std::filesystem::temp_directory_path() / ("evtol_motor_config_" + test);
  std::filesystem::create_directories(dir);
  const auto path = dir / "variant.yaml";
  std::ofstream(path) << text;
  return path.string();
}

TEST(MotorConfig, ErrorsNameFileKeyAndExpectation) {
  std::string path = motor_variant("kt_nm_per_a: 1.7016", "kt_nm_per_a: -1");
  std::string e = test::config_error_of([&] { load_motor_file(path); });
  EXPECT_EQ(e.rfind(path + ": kt_nm_per_a: must be > 0, got -1 (line ", 0), 0u) << e;

  path = motor_variant("no_load_current_a: 0.746", "no_load_current_a: 400");
  e = test::config_error_of([&] { load_motor_file(path); });
  EXPECT_EQ(e.rfind(path + ": no_load_current_a: must be below max_current_a (306.2 A), got 400", 0), 0u) << e;

  path = motor_variant("inertia_kgm2: 0.0922", "inertia_kg_m2: 0.0922");
  e = test::config_error_of([&] { load_motor_file(path); });
  EXPECT_NE(e.find(path + ": (top level): missing required key 'inertia_kgm2'"), std::string::npos) << e;

  path = motor_variant("max_current_a: 306.2", "max_current_a: lots");
  e = test::config_error_of([&] { load_motor_file(path); });
  EXPECT_NE(e.find(path + ": max_current_a: expected a number, got 'lots'"), std::string::npos) << e;

  path = motor_variant("max_current_a: 306.2", "max_current_a: 306.2\npeak_current_a: 400");
  e = test::config_error_of([&] { load_motor_file(path); });
  EXPECT_NE(e.find(path + ": peak_current_a: unknown key 'peak_current_a'"), std::string::npos) << e;

  e = test::config_error_of([&] { load_motor_file((kMotors / "no_such_motor.yaml").string()); });
  EXPECT_NE(e.find("no_such_motor.yaml: cannot open file"), std::string::npos) << e;
}

// ---- parameters ----------------------------------------------------------------------

TEST(ElectricDrive, BadParamsAreRejectedNamingTheValue) {
  const auto message = [](const std::function<void(ElectricDriveParams&)>& change,
                          DriveCommandKind kind = DriveCommandKind::kSpeed) {
    ElectricDriveParams p = emrax_drive(kind);
    change(p);
    try {
      ElectricDrive d(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message([](auto& p) { p.gear_ratio = -1; }), "drive 'emrax_268_hv': gear_ratio must be > 0, got -1");
  EXPECT_EQ(message([](auto& p) { p.gear_efficiency = 1.2; }),
            "drive 'emrax_268_hv': gear_efficiency must be in (0, 1], got 1.2");
  EXPECT_EQ(message([](auto& p) { p.drive_efficiency = 0; }),
            "drive 'emrax_268_hv': drive_efficiency must be in (0, 1], got 0");
  EXPECT_EQ(message([](auto& p) { p.max_modulation = 1.5; }),
            "drive 'emrax_268_hv': max_modulation must be in (0, 1.1027] (six-step: 2 sqrt(3) / pi), got 1.5");
  EXPECT_EQ(message([](auto& p) { p.motor.kt_nm_per_a = std::nan(""); }),
            "drive 'emrax_268_hv': motor.kt_nm_per_a must be > 0, got nan");
  EXPECT_EQ(message([](auto& p) { p.speed_bandwidth_radps = 0; }),
            "drive 'emrax_268_hv': speed_bandwidth_radps must be > 0, got 0");
  EXPECT_EQ(message([](auto& p) { p.speed_bandwidth_radps = 0; }, DriveCommandKind::kThrottle), "(no error)");
  EXPECT_EQ(message([](auto& p) { p.rotor_inertia_kgm2 = 0, p.motor.inertia_kgm2 = 0; }),
            "drive 'emrax_268_hv': rotor_inertia_kgm2 + gear_ratio^2 motor.inertia_kgm2 must be > 0, got 0");
  EXPECT_EQ(message([](auto& p) { p.drive_max_current_a = -5; }),
            "drive 'emrax_268_hv': drive_max_current_a must be > 0, got -5");
}

// ---- steady state: the motor's equations and the datasheet ---------------------------

TEST(ElectricDrive, SteadyStateIsTheMotorsOwnEquations) {
  const ElectricDrive d(emrax_drive(DriveCommandKind::kThrottle));
  const MotorParams& m = d.params().motor;
  const double duty = 0.775, w = 100.0, wm = 300.0;
  const DriveOutput o = eval(d, drive_input(duty, kHoverTorqueNm), w, 0.0);
  const double i0 = m.no_load_current_a * wm / m.no_load_speed_radps;
  ASSERT_FALSE(o.current_limited);
  EXPECT_NEAR(o.current_a, (duty * 0.95 * kBusV - m.kt_nm_per_a * wm) / m.resistance_ohm, 1e-9);
  EXPECT_NEAR(o.phase_voltage_v, duty * 0.95 * kBusV, 1e-9);  // v = k_t w_m + R i
  EXPECT_NEAR(o.motor_torque_nm, m.kt_nm_per_a * (o.current_a - i0), 1e-9);
  EXPECT_NEAR(o.rotor_torque_nm, 3.0 * 0.97 * o.motor_torque_nm, 1e-9);
  EXPECT_NEAR(o.bus_power_w, o.phase_voltage_v * o.current_a / 0.979, 1e-6);
  EXPECT_DOUBLE_EQ(o.motor_speed_radps, wm);
}

// [L]'s point 2 with the i_0 the motor file took from point 1: speed, torque, current and
// efficiency of a published operating point (direct drive, as on the dynamometer, 400 Vdc).
TEST(ElectricDrive, LetrikaOperatingPointWithinAFewPercent) {
  ElectricDriveParams p = emrax_drive(DriveCommandKind::kSpeed);
  p.gear_ratio = 1.0, p.gear_efficiency = 1.0, p.max_modulation = 1.0;
  for (const LetrikaPoint& pt : {kLetrika1, kLetrika2}) {
    SCOPED_TRACE(pt.rpm);
    p.drive_efficiency = pt.eta_ecu;
    const ElectricDrive d(p);
    const double w = rpm_to_radps(pt.rpm);
    DriveInput in = drive_input(w, pt.torque_nm);
    in.bus_voltage_v = 400.0;
    std::array<double, 2> xdot{};
    const DriveOutput o = eval(d, in, w, 0.0, &xdot);
    EXPECT_NEAR(xdot[0], 0.0, 1e-9);  // steady: the motor holds the load
    EXPECT_FALSE(o.voltage_limited || o.current_limited);
    EXPECT_NEAR(o.shaft_power_w, pt.pmech_kw * 1e3, 0.001 * pt.pmech_kw * 1e3);  // [L] rounds speed to 1 rpm
    const double eta_m = o.shaft_power_w / (o.phase_voltage_v * o.current_a);
    const double current_arms = o.current_a * kArmsPerDcAmp;
    // Point 1 is where i_0 came from; point 2: current -4.4 %, efficiency +0.1 point.
    EXPECT_NEAR(current_arms / pt.current_arms - 1.0, -0.044, 0.005);
    EXPECT_NEAR(eta_m, pt.eta_m, 0.0015);
    EXPECT_NEAR(o.shaft_power_w / o.bus_power_w, pt.eta_m * pt.eta_ecu, 0.0025);
  }
}

TEST(ElectricDrive, NoLoadSpeedAndPeakTorqueMatchTheDatasheet) {
  ElectricDriveParams p = emrax_drive(DriveCommandKind::kThrottle);
  p.gear_ratio = 1.0, p.gear_efficiency = 1.0, p.max_modulation = 1.0;  // space-vector PWM's linear limit
  const ElectricDrive d(p);
  DriveInput in = drive_input(1.0, 0.0);
  in.bus_voltage_v = 400.0;
  // Full duty, no load: the speed where the current only covers i_0.
  const MotorParams& m = p.motor;
  const double i0_per = m.no_load_current_a / m.no_load_speed_radps;
  const double w_nl = 400.0 / (m.kt_nm_per_a + m.resistance_ohm * i0_per);
  std::array<double, 2> xdot{};
  eval(d, in, w_nl, 0.0, &xdot);
  EXPECT_NEAR(xdot[0], 0.0, 1e-9);
  // [T]: "specific idle speed (no load)" 5.4 rpm per Vdc; the model: 5.61 (+3.9 %).
  EXPECT_NEAR(radps_to_rpm(w_nl) / 400.0 / 5.4 - 1.0, 0.039, 0.002);
  // At the current limit from rest: [T]'s 500 Nm peak; the model +4.2 % (linear in current).
  const DriveOutput o = eval(d, in, 0.0, 0.0);
  EXPECT_TRUE(o.current_limited);
  EXPECT_DOUBLE_EQ(o.current_a, m.max_current_a);
  EXPECT_NEAR(o.motor_torque_nm / 500.0 - 1.0, 0.042, 0.002);
}

// ---- speed mode ----------------------------------------------------------------------

// Unsaturated, the loop is linear (electric_drive.h): w = w0 + step (1 - exp(-b t / 2) (1 - b t / 2)).
TEST(ElectricDrive, SpeedStepHasTheConfiguredBandwidthAndNoSteadyError) {
  const ElectricDrive d(emrax_drive(DriveCommandKind::kSpeed));
  const double wbw = d.params().speed_bandwidth_radps, step = 0.5;
  DriveRk4 sim{d, [&](double, double) { return drive_input(kHoverRadps + step, kHoverTorqueNm); }};
  d.initial_state(kHoverRadps, sim.x);
  std::array<double, 2> xdot{};
  eval(d, drive_input(kHoverRadps + step, kHoverTorqueNm), kHoverRadps, 0.0, &xdot);
  EXPECT_NEAR(xdot[0], wbw * step, 1e-9 * wbw * step);  // the rate of a lag of time constant 1 / w_bw
  double t63 = -1.0, worst = 0.0;
  while (sim.t < 2.0 - 1e-9) {
    const double w_prev = sim.x[0];
    sim.step(kStepS);
    const double y = (sim.x[0] - kHoverRadps) / step;
    const double b = wbw * sim.t / 2.0;
    worst = std::max(worst, std::abs(y - (1.0 - std::exp(-b) * (1.0 - b))));
    const double y_prev = (w_prev - kHoverRadps) / step;
    if (t63 < 0.0 && y >= 1.0 - std::exp(-1.0)) t63 = sim.t - kStepS * (y - 0.632120558) / (y - y_prev);
    EXPECT_FALSE(eval(d, drive_input(kHoverRadps + step, kHoverTorqueNm), sim.x[0], sim.x[1]).current_limited);
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(t63 * wbw, 0.8651, 0.005);  // 63 % at 0.865 / w_bw (1 / w_bw within 14 %)
  EXPECT_NEAR(sim.x[0], kHoverRadps + step, 1e-7);  // 40 / w_bw later: no steady error
}

TEST(ElectricDrive, SpeedLoopHoldsThroughALoadStep) {
  const ElectricDrive d(emrax_drive(DriveCommandKind::kSpeed));
  DriveRk4 sim{d, [&](double t, double) { return drive_input(kHoverRadps, t < 0.5 ? kHoverTorqueNm : 750.0); }};
  d.initial_state(kHoverRadps, sim.x);
  while (sim.t < 1.5 - 1e-9) {
    sim.step(kStepS);
    ASSERT_NEAR(sim.x[0], kHoverRadps, 1e-9) << sim.t;  // the feed-forward carries the load
  }
  const DriveOutput o = eval(d, drive_input(kHoverRadps, 750.0), sim.x[0], sim.x[1]);
  EXPECT_NEAR(o.rotor_torque_nm, 750.0, 1e-9);
}

TEST(ElectricDrive, CurrentSaturationBoundsTheAccelerationAndDoesNotWindUp) {
  const ElectricDrive d(emrax_drive(DriveCommandKind::kSpeed));
  const MotorParams& m = d.params().motor;
  const double j = d.shaft_inertia_kgm2(), target = 120.0;
  for (double scale : {1.0, 0.5}) {
    SCOPED_TRACE(scale);
    const auto input = [&](double, double) {
      DriveInput in = drive_input(target, kHoverTorqueNm);
      in.max_current_scale = scale;
      return in;
    };
    DriveRk4 sim{d, input};
    d.initial_state(kHoverRadps, sim.x);
    const double i_lim = std::min(m.max_current_a, 400.0 * scale);
    double peak = 0.0;
    int saturated_steps = 0;
    while (sim.t < 6.0 - 1e-9) {
      std::array<double, 2> xdot{};
      const DriveOutput o = eval(d, input(sim.t, sim.x[0]), sim.x[0], sim.x[1], &xdot);
      if (o.current_limited) {
        ++saturated_steps;
        const double i0 = m.no_load_current_a * o.motor_speed_radps / m.no_load_speed_radps;
        ASSERT_DOUBLE_EQ(o.current_a, i_lim);
        // T_max / J: the limit current's torque through the gearbox, less the load.
        ASSERT_NEAR(xdot[0], (3.0 * 0.97 * m.kt_nm_per_a * (i_lim - i0) - kHoverTorqueNm) / j, 1e-9);
        ASSERT_EQ(xdot[1], 0.0);  // conditional integration: held
      }
      sim.step(kStepS);
      peak = std::max(peak, sim.x[0]);
    }
    EXPECT_GT(saturated_steps, 20);
    EXPECT_LT((peak - target) / (target - kHoverRadps), 0.135);  // no more than the linear loop's
    EXPECT_NEAR(sim.x[0], target, 1e-6);
  }
}

TEST(ElectricDrive, VoltageLimitBoundsTheSpeed) {
  const ElectricDrive d(emrax_drive(DriveCommandKind::kSpeed));
  const MotorParams& m = d.params().motor;
  const double bus = 560.0, v_max = 0.95 * bus, j = d.shaft_inertia_kgm2();
  const auto input = [&](double, double) {
    DriveInput in = drive_input(120.0, kHoverTorqueNm);
    in.bus_voltage_v = bus;
    return in;
  };
  DriveRk4 sim{d, input};
  d.initial_state(kHoverRadps, sim.x);
  const double i0_per = m.no_load_current_a / m.no_load_speed_radps;
  // Where the voltage-limited current i = (v_max - k_t 3 w) / R holds the load.
  const auto rotor_torque_at = [&](double w) {
    return 3.0 * 0.97 * m.kt_nm_per_a * ((v_max - m.kt_nm_per_a * 3.0 * w) / m.resistance_ohm - i0_per * 3.0 * w);
  };
  const double slope = rotor_torque_at(1.0) - rotor_torque_at(0.0);
  const double w_v = (kHoverTorqueNm - rotor_torque_at(0.0)) / slope;
  while (sim.t < 3.0 - 1e-9) {
    std::array<double, 2> xdot{};
    const DriveOutput o = eval(d, input(0, 0), sim.x[0], sim.x[1], &xdot);
    if (o.voltage_limited) {
      ASSERT_NEAR(o.phase_voltage_v, v_max, 1e-9);
      ASSERT_NEAR(xdot[0], (rotor_torque_at(sim.x[0]) - kHoverTorqueNm) / j, 1e-9);
      ASSERT_EQ(xdot[1], 0.0);
    }
    sim.step(kStepS);
  }
  EXPECT_NEAR(sim.x[0], w_v, 1e-6);
  EXPECT_LT(w_v, 120.0);
}

// ---- throttle mode -------------------------------------------------------------------

// Q = c w^2 (a fixed-pitch rotor). The steady speed solves n eta_g k_t ((d V - k_t n w) / R -
// i_0' n w) = c w^2; about it the speed is a first-order lag of time constant
//   tau = J / (dQ/dw - dT/dw) = J / (2 c w* + n^2 eta_g k_t (k_t / R + i_0'))
// (the motor-load stability condition dT/dw < dQ/dw: Leonhard, Control of Electrical
// Drives, 3rd ed., 2001, the mechanical system's steady-state stability).
TEST(ElectricDrive, ThrottleStepFromRestSettlesWithThePredictedTimeConstant) {
  const ElectricDrive d(emrax_drive(DriveCommandKind::kThrottle));
  const MotorParams& m = d.params().motor;
  const double c = kHoverTorqueNm / (kHoverRadps * kHoverRadps), duty = 0.8, n = 3.0, eta = 0.97;
  const double j = d.shaft_inertia_kgm2(), i0p = m.no_load_current_a / m.no_load_speed_radps;
  const double kv = n * n * eta * m.kt_nm_per_a * (m.kt_nm_per_a / m.resistance_ohm + i0p);
  const double t0 = n * eta * m.kt_nm_per_a * duty * 0.95 * kBusV / m.resistance_ohm;
  const double w_star = (-kv + std::sqrt(kv * kv + 4 * c * t0)) / (2 * c);
  const double tau = j / (2 * c * w_star + kv);
  const auto input = [&](double, double w) { return drive_input(duty, c * w * w); };
  DriveRk4 sim{d, input};
  d.initial_state(0.0, sim.x);
  double t_1pct = -1.0, t_01pct = -1.0, dev_prev = 1.0;
  int limited = 0;
  while (sim.t < 5.0 - 1e-9) {
    std::array<double, 2> xdot{};
    const DriveOutput o = eval(d, input(0, sim.x[0]), sim.x[0], sim.x[1], &xdot);
    ASSERT_EQ(xdot[1], 0.0);
    if (o.current_limited) {
      ++limited;
      const double i0 = i0p * o.motor_speed_radps;
      ASSERT_NEAR(xdot[0], (n * eta * m.kt_nm_per_a * (m.max_current_a - i0) - c * sim.x[0] * sim.x[0]) / j, 1e-9);
    }
    sim.step(kStepS);
    const double dev = (w_star - sim.x[0]) / w_star;
    // Log-linear interpolation of the crossing inside the step.
    const auto cross = [&](double level) { return sim.t - kStepS * std::log(level / dev) / std::log(dev_prev / dev); };
    if (t_1pct < 0.0 && dev <= 0.01) t_1pct = cross(0.01);
    if (t_01pct < 0.0 && dev <= 0.001) t_01pct = cross(0.001);
    dev_prev = dev;
  }
  EXPECT_GT(limited, 5);  // from rest the current limit acts first
  EXPECT_NEAR(sim.x[0], w_star, 1e-9 * w_star);
  EXPECT_NEAR(w_star, kHoverRadps, 5.0);  // duty 0.8: near the hover speed (the setup's sanity)
  EXPECT_NEAR((t_01pct - t_1pct) / (tau * std::log(10.0)), 1.0, 0.02);
}

// ---- energy, limits, faults, signs -----------------------------------------------------

TEST(ElectricDrive, EnergyClosesInEveryRegime) {
  int cases = 0;
  for (DriveCommandKind kind : {DriveCommandKind::kSpeed, DriveCommandKind::kThrottle}) {
    for (bool regen : {false, true}) {
      ElectricDriveParams p = emrax_drive(kind);
      p.regenerative = regen;
      const ElectricDrive d(p);
      for (double w : {-60.0, -5.0, 0.0, 40.0, 100.0, 140.0, 300.0}) {
        for (double cmd : kind == DriveCommandKind::kSpeed ? std::array<double, 3>{-50.0, 100.0, 160.0}
                                                            : std::array<double, 3>{0.0, 0.5, 1.0}) {
          for (double load : {-300.0, 0.0, 500.0}) {
            for (int fault = 0; fault < 4; ++fault) {
              DriveInput in = drive_input(cmd, load);
              in.motor_failed = fault == 1;
              in.current_scale = fault == 2 ? 0.4 : 1.0;
              in.max_current_scale = fault == 3 ? 0.3 : 1.0;
              std::array<double, 2> xdot{};
              const DriveOutput o = eval(d, in, w, 2.0, &xdot);
              const double losses = o.copper_loss_w + o.iron_friction_loss_w + o.gear_loss_w + o.drive_loss_w;
              const double scale = 1.0 + std::abs(o.bus_power_w) + std::abs(o.shaft_power_w);
              SCOPED_TRACE(::testing::Message() << "w " << w << " cmd " << cmd << " load " << load << " fault "
                                                << fault << " regen " << regen);
              ASSERT_TRUE(std::isfinite(o.bus_power_w) && std::isfinite(xdot[0]) && std::isfinite(xdot[1]));
              ASSERT_NEAR(o.bus_power_w, o.shaft_power_w + losses, 1e-12 * scale);
              // Shaft power = load power + the rate of the rotating parts' kinetic energy.
              ASSERT_NEAR(o.shaft_power_w, load * w + d.shaft_inertia_kgm2() * w * xdot[0], 1e-12 * scale);
              for (double loss : {o.copper_loss_w, o.iron_friction_loss_w, o.gear_loss_w, o.drive_loss_w}) {
                ASSERT_GE(loss, -1e-12 * scale);
              }
              if (!regen && w >= 0.0) {
                ASSERT_GE(o.current_a, 0.0);
              }
              ++cases;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(cases, 2 * 2 * 7 * 3 * 3 * 4);
}

TEST(ElectricDrive, CurrentScaleCutsTheDrawnCurrentAndHoldsTheIntegral) {
  ElectricDriveParams p = emrax_drive(DriveCommandKind::kSpeed);
  p.regenerative = true;
  const ElectricDrive d(p);
  DriveInput in = drive_input(kHoverRadps + 1.0, kHoverTorqueNm);
  std::array<double, 2> full_rate{}, cut_rate{};
  const DriveOutput full = eval(d, in, kHoverRadps, 0.0, &full_rate);
  in.current_scale = 0.5;
  const DriveOutput cut = eval(d, in, kHoverRadps, 0.0, &cut_rate);
  EXPECT_NEAR(cut.current_a, 0.5 * full.current_a, 1e-12);
  EXPECT_LT(cut.bus_power_w, 0.5 * full.bus_power_w);  // the copper loss falls with i^2
  EXPECT_TRUE(cut.current_limited);
  EXPECT_EQ(full_rate[1], 1.0);  // the speed error
  EXPECT_EQ(cut_rate[1], 0.0);   // held: the error pushes up, the current is cut
  // Braking into the bus is not the battery's to limit.
  in = drive_input(kHoverRadps - 2.0, -200.0);
  const DriveOutput braking = eval(d, in, kHoverRadps, 0.0);
  in.current_scale = 0.5;
  const DriveOutput braking_cut = eval(d, in, kHoverRadps, 0.0);
  ASSERT_LT(braking.current_a, 0.0);
  EXPECT_EQ(braking_cut.current_a, braking.current_a);
  EXPECT_NEAR(braking.bus_power_w, braking.phase_voltage_v * braking.current_a * 0.979, 1e-9);
}

TEST(ElectricDrive, FailedMotorDrawsNothingAndLeavesOnlyItsDrag) {
  const ElectricDrive d(emrax_drive(DriveCommandKind::kSpeed));
  const MotorParams& m = d.params().motor;
  DriveInput in = drive_input(kHoverRadps + 10.0, kHoverTorqueNm);
  in.motor_failed = true;
  std::array<double, 2> xdot{};
  const DriveOutput o = eval(d, in, kHoverRadps, 3.0, &xdot);
  const double drag = m.kt_nm_per_a * m.no_load_current_a * 300.0 / m.no_load_speed_radps;
  EXPECT_EQ(o.current_a, 0.0);
  EXPECT_EQ(o.bus_power_w, 0.0);
  EXPECT_NEAR(o.motor_torque_nm, -drag, 1e-12);
  EXPECT_NEAR(o.rotor_torque_nm, -3.0 * drag / 0.97, 1e-12);  // the rotor drives the gearbox
  EXPECT_NEAR(o.phase_voltage_v, m.kt_nm_per_a * 300.0, 1e-9);  // open terminals: the back-EMF
  EXPECT_NEAR(xdot[0], (o.rotor_torque_nm - kHoverTorqueNm) / d.shaft_inertia_kgm2(), 1e-12);
  EXPECT_EQ(xdot[1], 0.0);
  // A dead bus acts the same.
  in.motor_failed = false;
  in.bus_voltage_v = 0.0;
  EXPECT_EQ(eval(d, in, kHoverRadps, 3.0).current_a, 0.0);
}

TEST(ElectricDrive, BackwardsRotationKeepsTheSigns) {
  ElectricDriveParams p = emrax_drive(DriveCommandKind::kThrottle);
  p.regenerative = true;
  const ElectricDrive d(p);
  // Windmilling backwards at throttle 0 (the duty asks for shorted terminals; the drive
  // limits the current): current and drag both oppose the rotation, the power goes to the bus.
  const DriveOutput o = eval(d, drive_input(0.0, -50.0), -20.0, 0.0);
  EXPECT_GT(o.current_a, 0.0);
  EXPECT_GT(o.rotor_torque_nm, 0.0);
  EXPECT_LT(o.shaft_power_w, 0.0);
  EXPECT_LT(o.bus_power_w, 0.0);
  EXPECT_GT(o.iron_friction_loss_w, 0.0);
  // A failed motor turning backwards: the drag still opposes the rotation.
  DriveInput in = drive_input(0.0, 0.0);
  in.motor_failed = true;
  EXPECT_GT(eval(d, in, -20.0, 0.0).motor_torque_nm, 0.0);
}

TEST(ElectricDrive, NonRegenerativeDriveTurnsOffWhenTheBusCannotHoldTheSpeed) {
  const ElectricDrive d(emrax_drive(DriveCommandKind::kSpeed));
  DriveInput in = drive_input(kHoverRadps, kHoverTorqueNm);
  in.bus_voltage_v = 400.0;  // 0.95 x 400 V < the back-EMF at 100 rad/s (510 V)
  const DriveOutput o = eval(d, in, kHoverRadps, 0.0);
  EXPECT_EQ(o.current_a, 0.0);
  EXPECT_TRUE(o.voltage_limited);
  ElectricDriveParams p = emrax_drive(DriveCommandKind::kSpeed);
  p.regenerative = true;
  const DriveOutput r = eval(ElectricDrive(p), in, kHoverRadps, 0.0);
  EXPECT_LT(r.current_a, 0.0);  // brakes into the bus at the voltage bound, within the limit
  EXPECT_GE(r.current_a, -p.motor.max_current_a);
}

// The powertrain's throttle bus solve uses the bus power alone (powertrain.cpp): it must be
// what evaluate() draws, in every regime (motoring, current-limited, regenerating, failed).
TEST(ElectricDrive, ThrottleBusPowerIsWhatEvaluateDraws) {
  for (bool regen : {false, true}) {
    ElectricDriveParams p = emrax_drive(DriveCommandKind::kThrottle);
    p.regenerative = regen;
    const ElectricDrive d(p);
    for (double duty : {0.0, 0.1, 0.37, 0.68, 1.0}) {
      for (double w : {0.0, 20.0, 93.0, 140.0, 260.0}) {
        for (double scale : {1.0, 0.4}) {
          for (bool failed : {false, true}) {
            DriveInput in;
            in.command = duty;
            in.bus_voltage_v = kBusV;
            in.max_current_scale = scale;
            in.motor_failed = failed;
            double x[ElectricDrive::state_size()] = {w, 0.0};
            DriveOutput o;
            d.evaluate(in, x, o, {});
            EXPECT_EQ(d.throttle_bus_power_w(in, w), o.bus_power_w)
                << "regen " << regen << " duty " << duty << " w " << w << " scale " << scale << " failed " << failed;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace evtol
