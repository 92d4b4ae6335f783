#include "campaign/flight_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim_core/math/units.h"

namespace evtol::campaign {
namespace {

double measured(double v) { return v < 0.0 ? std::numeric_limits<double>::quiet_NaN() : v; }

}  // namespace

const std::vector<MetricDefinition>& metric_definitions() {
  static const std::vector<MetricDefinition> d = {
      {"flight_time_s", "sim time when the mission finished (or the run stopped), s"},
      {"max_height_m", "highest point above the start, m"},
      {"hover_height_error_m", "max |height - target| in hover once within 0.5 m of the target, m"},
      {"transition_max_abs_pitch_rate_deg_s", "max |pitch rate| in transition and back-transition, deg/s"},
      {"cruise_speed_error_mps", "max |airspeed - target| in fixed-wing flight once at the target, m/s"},
      {"cruise_height_error_m", "max |height - target| in fixed-wing flight once at the target speed, m"},
      {"max_abs_roll_deg", "max |roll| airborne, deg"},
      {"max_abs_pitch_deg", "max |pitch| airborne, deg"},
      {"touchdown_sink_rate_mps", "sink rate in the frame before the first touchdown after 2 m up, m/s"},
      {"touchdown_distance_m", "horizontal distance of the touchdown from the start, m"},
      {"final_state_of_charge", "the pack's state of charge at the end, 0..1"},
      {"energy_used_kwh", "energy the pack delivered, kWh"},
  };
  return d;
}

int metric_index(const std::string& name) {
  const auto& d = metric_definitions();
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (name == d[i].name) return static_cast<int>(i);
  }
  return -1;
}

FlightMetrics::FlightMetrics(int trace_every) : trace_every_(std::max(1, trace_every)) {}

void FlightMetrics::record(double t_s, const VehicleTruth& truth, fcs::Mode mode, const fcs::Telemetry& tel,
                           const PowertrainTruth* pack) {
  using fcs::Mode;
  if (!started_) {
    started_ = true;
    d0_ = truth.pos_ned_m.z();
    n0_ = truth.pos_ned_m.x();
    e0_ = truth.pos_ned_m.y();
  }
  const double h = d0_ - truth.pos_ned_m.z();
  const double airspeed = truth.true_airspeed_mps;
  const double q_deg = rad_to_deg(truth.omega_body_radps.y());
  const bool wow = truth.loads.weight_on_wheels;
  t_end_ = t_s;
  max_height_ = std::max(max_height_, h);
  if (mode == Mode::kHover) {
    // The controller enters hover while it still captures the height (climbing at 1.5 m/s):
    // the error counts once within 0.5 m of each target height, as the cruise's below.
    if (tel.target_height_m != hover_target_) {
      hover_target_ = tel.target_height_m;
      hover_reached_ = false;
    }
    if (std::abs(h - tel.target_height_m) < 0.5) hover_reached_ = true;
    if (hover_reached_) hover_err_ = std::max(hover_err_, std::abs(h - tel.target_height_m));
  }
  if (mode == Mode::kTransition || mode == Mode::kBackTransition) transition_q_ = std::max(transition_q_, std::abs(q_deg));
  if (mode == Mode::kFixedWing) {
    if (tel.target_speed_mps != last_target_speed_) {
      last_target_speed_ = tel.target_speed_mps;
      reached_ = false;
    }
    if (std::abs(airspeed - tel.target_speed_mps) < 1.0) reached_ = true;
    if (reached_) {
      cruise_speed_err_ = std::max(cruise_speed_err_, std::abs(airspeed - tel.target_speed_mps));
      cruise_height_err_ = std::max(cruise_height_err_, std::abs(h - tel.target_height_m));
    }
  }
  if (!wow) {
    // The gear may leave and touch the ground again in the lift-off: the touchdown is the
    // first contact after the aircraft has been 2 m up.
    if (h > 2.0) airborne_ = true;
    max_roll_ = std::max(max_roll_, std::abs(rad_to_deg(truth.euler.roll_rad)));
    max_pitch_ = std::max(max_pitch_, std::abs(rad_to_deg(truth.euler.pitch_rad)));
  } else if (airborne_ && !touched_) {
    touched_ = true;
    sink_ = std::max(0.0, last_sink_mps_);
    touchdown_distance_ = std::hypot(truth.pos_ned_m.x() - n0_, truth.pos_ned_m.y() - e0_);
  }
  last_sink_mps_ = truth.vel_ned_mps.z();
  if (pack) {
    soc_ = pack->state_of_charge;
    energy_j_ = pack->energy_delivered_j;
  }
  if (frames_++ % trace_every_ == 0) {
    trace_.push_back({t_s, h, airspeed, -truth.vel_ned_mps.z(), q_deg, rad_to_deg(truth.euler.roll_rad),
                      rad_to_deg(truth.euler.pitch_rad), truth.tilt_rad.empty() ? 0.0 : rad_to_deg(truth.tilt_rad[0]),
                      pack ? pack->state_of_charge : std::numeric_limits<double>::quiet_NaN(), fcs::to_string(mode)});
  }
}

std::vector<double> FlightMetrics::values() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {started_ ? t_end_ : nan,
          started_ ? max_height_ : nan,
          measured(hover_err_),
          measured(transition_q_),
          measured(cruise_speed_err_),
          measured(cruise_height_err_),
          measured(max_roll_),
          measured(max_pitch_),
          measured(sink_),
          measured(touchdown_distance_),
          measured(soc_),
          energy_j_ < 0.0 ? nan : energy_j_ / 3.6e6};
}

}  // namespace evtol::campaign
