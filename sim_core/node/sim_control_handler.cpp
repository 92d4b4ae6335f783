#include "sim_core/node/sim_control_handler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <spdlog/spdlog.h>

namespace evtol {

namespace msg = evtol_msgs::msg;

ControlEffect apply_sim_control(const msg::SimControl& c, Simulation& sim, FramePolicy& policy) {
  ControlEffect e;
  switch (c.command()) {
    case msg::SIM_COMMAND_RESET:
      if (!std::isfinite(c.reset_trim_airspeed_mps()) ||
          (c.reset_trim_airspeed_mps() >= 0.0 && !(c.reset_altitude_m() > 0.0 && c.reset_altitude_m() < 20000.0))) {
        throw std::invalid_argument("RESET: trim airspeed must be finite and the altitude in (0, 20000) m");
      }
      if (c.reset_trim_airspeed_mps() < 0.0) {
        sim.reset();
      } else {
        sim.reset_to_trim(c.reset_trim_airspeed_mps(), c.reset_altitude_m());
      }
      e.reset = e.clear_pacing = true;
      e.message = "reset to frame 0";
      spdlog::info("{}", e.message);
      break;
    case msg::SIM_COMMAND_PAUSE:
      policy.pause();
      break;
    case msg::SIM_COMMAND_RESUME:
      e.clear_pacing = e.restart_clock = true;
      policy.resume();
      break;
    case msg::SIM_COMMAND_STEP:
      if (!policy.step(c.step_frames())) {
        e.message = "STEP ignored: the sim is not paused";
        break;
      }
      e.clear_pacing = true;
      e.message = "stepping " + std::to_string(c.step_frames()) + " frames";
      break;
    case msg::SIM_COMMAND_SET_MODE:
      policy.set_mode(c.mode() == msg::SIM_MODE_LOCKSTEP ? SimModeKind::kLockstep : SimModeKind::kRealtime);
      e.clear_pacing = e.restart_clock = true;
      e.message = std::string("mode ") + to_string(policy.mode());
      spdlog::info("{}", e.message);
      break;
    case msg::SIM_COMMAND_INJECT_FAULT: {
      if (!std::isfinite(c.fault_value())) throw std::invalid_argument("INJECT_FAULT: fault_value is not finite");
      switch (c.fault()) {
        case msg::FAULT_ROTOR_FAILURE: sim.fail_rotor(static_cast<int>(c.fault_index())); break;
        case msg::FAULT_GNSS_OUTAGE: sim.set_sensor_fault(SensorChannel::kGnss, SensorFaultMode::kDropout, 0.0); break;
        case msg::FAULT_AIR_DATA_BLOCKED:
          sim.set_sensor_fault(SensorChannel::kAirspeed, SensorFaultMode::kFreeze, 0.0);
          break;
        case msg::FAULT_GYRO_BIAS: sim.set_sensor_fault(SensorChannel::kGyro, SensorFaultMode::kBias, c.fault_value()); break;
        case msg::FAULT_MOTOR_FAILURE: sim.fail_motor(static_cast<int>(c.fault_index())); break;
        case msg::FAULT_DRIVE_CURRENT_LIMIT:
          sim.limit_drive_current(static_cast<int>(c.fault_index()), c.fault_value());
          break;
        case msg::FAULT_CELL_STRINGS_LOST: {
          const double n = c.fault_value();
          if (n != std::floor(n) || n < 1.0 || n > 1e6) {
            throw std::invalid_argument("INJECT_FAULT: cell strings lost: fault_value must be a whole number >= 1, got " +
                                        std::to_string(n));
          }
          sim.lose_cell_strings(static_cast<int>(n));
          break;
        }
        case msg::FAULT_SENSOR_FREEZE:
        case msg::FAULT_SENSOR_BIAS:
        case msg::FAULT_SENSOR_DRIFT:
        case msg::FAULT_SENSOR_NOISE_SCALE:
        case msg::FAULT_SENSOR_SPIKES:
        case msg::FAULT_SENSOR_DROPOUT: {
          if (c.fault_index() >= static_cast<std::uint32_t>(kSensorChannels)) {
            throw std::invalid_argument("INJECT_FAULT: sensor channel " + std::to_string(c.fault_index()) +
                                        " out of 0..5 (accel, gyro, magnetometer, barometer, airspeed, gnss)");
          }
          const auto mode = static_cast<SensorFaultMode>(c.fault() - msg::FAULT_SENSOR_FREEZE);
          sim.set_sensor_fault(static_cast<SensorChannel>(c.fault_index()), mode, c.fault_value(),
                               mode == SensorFaultMode::kSpikes ? kSimControlSpikeProbability : 0.0);
          break;
        }
        case msg::FAULT_ACTUATOR_STUCK:
        case msg::FAULT_ACTUATOR_RATE_LIMIT:
        case msg::FAULT_ACTUATOR_EFFECTIVENESS:
        case msg::FAULT_ACTUATOR_HARD_OVER:
        case msg::FAULT_ACTUATOR_REVERSED:
          sim.set_actuator_fault(static_cast<int>(std::min<std::uint32_t>(c.fault_index(), 1u << 30)),
                                 static_cast<ActuatorFaultMode>(c.fault() - msg::FAULT_ACTUATOR_STUCK + 1),
                                 c.fault_value());
          break;
        default: throw std::invalid_argument("INJECT_FAULT: unknown fault kind " + std::to_string(c.fault()));
      }
      e.message = "fault injected";
      std::string active;
      for (const std::string& f : sim.active_faults()) active += (active.empty() ? "" : ", ") + f;
      spdlog::warn("{}: now active: {}", e.message, active);
      break;
    }
    case msg::SIM_COMMAND_CLEAR_FAULTS:
      sim.clear_faults();
      e.message = "faults cleared";
      break;
    case msg::SIM_COMMAND_STOP:
      policy.stop("stop requested");
      break;
    case msg::SIM_COMMAND_SET_WIND: {
      sim.set_mean_wind(c.wind_speed_mps(), c.wind_from_deg());
      char m[96];
      std::snprintf(m, sizeof m, "wind %.1f m/s from %.0f deg", c.wind_speed_mps(), c.wind_from_deg());
      e.message = m;
      spdlog::info("{}", e.message);
      break;
    }
    case msg::SIM_COMMAND_GUST: {
      const msg::Vector3& a = c.gust_amplitude_ned_mps();
      sim.add_gust(Vec3(a.x(), a.y(), a.z()), c.gust_rise_s(), c.gust_pulse() ? GustShape::kPulse : GustShape::kRamp);
      char m[128];
      std::snprintf(m, sizeof m, "gust [%.1f, %.1f, %.1f] m/s NED over %.2f s (%s)", a.x(), a.y(), a.z(), c.gust_rise_s(),
                    c.gust_pulse() ? "pulse" : "ramp");
      e.message = m;
      spdlog::info("{}", e.message);
      break;
    }
    case msg::SIM_COMMAND_SET_TURBULENCE: {
      std::optional<AirframeTurbulenceParams> p;
      switch (c.turbulence_level()) {
        case msg::TURBULENCE_NONE: break;
        case msg::TURBULENCE_LIGHT: p = AirframeTurbulenceParams{}; p->level = TurbulenceLevel::kLight; break;
        case msg::TURBULENCE_MODERATE: p = AirframeTurbulenceParams{}; p->level = TurbulenceLevel::kModerate; break;
        case msg::TURBULENCE_SEVERE: p = AirframeTurbulenceParams{}; p->level = TurbulenceLevel::kSevere; break;
        default:
          throw std::invalid_argument("SET_TURBULENCE: unknown turbulence level " + std::to_string(c.turbulence_level()));
      }
      if (p) p->seed = c.turbulence_seed();
      sim.set_turbulence(p);
      e.message = p ? std::string("turbulence ") + to_string(p->level) + ", seed " + std::to_string(c.turbulence_seed())
                    : std::string("turbulence off");
      spdlog::info("{}", e.message);
      break;
    }
    default:
      throw std::invalid_argument("unknown SimControl command " + std::to_string(c.command()));
  }
  return e;
}

}  // namespace evtol
