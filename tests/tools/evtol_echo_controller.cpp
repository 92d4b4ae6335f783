// A minimal DDS controller for tests and latency measurements: it answers every
// SensorSample at once with an ActuatorCommand for that frame. Its law is a pure
// function of the sample (so a repeated sample gets the same answer and lockstep
// runs stay deterministic): all rotors at one speed (or one throttle) and one collective,
//   collective = base + kp (target - h) - kd * climb_rate,
// with h the pressure altitude above the first sample's and the climb rate from
// GNSS; without --climb-to, collective = base. Test hooks: --exit-after N answers
// and crash (_exit, no clean-up), --silent-after N frames answered and stay connected.
//
//   evtol_echo_controller --aircraft FILE [--domain N] [--name NAME] [--rotor-speed RADPS]
//       [--throttle X] [--collective-deg DEG] [--climb-to M] [--exit-after N] [--silent-after N] [--wall-s S]
//   (evtol_echo_controller --help says what each means)

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "common/cli.h"
#include "evtol_msgs/actuator_commandPubSubTypes.h"
#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "idl/dds_context.h"
#include "idl/contract/actuator_layout.h"
#include "sim_core/math/units.h"
#include "idl/conversions.h"

namespace {

using namespace eprosima::fastdds::dds;
namespace msg = evtol_msgs::msg;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

struct Options {
  std::string aircraft, name = "echo_controller", profiles;
  int domain = 0;
  std::uint32_t vehicle = 1;
  double rotor_speed = 100.0, collective_deg = 0.0, climb_to = std::nan("");
  double throttle = std::nan("");  // the rotors' throttle (an aircraft whose powertrain takes it), else speed
  long exit_after = -1, silent_after = -1;
  double wall_s = 0.0;
};

class Echo : public DataReaderListener {
 public:
  Echo(const Options& o, const evtol::ActuatorLayout& a, DataWriter* w) : o_(o), controls_(a.make_controls()), w_(w) {}

  void on_data_available(DataReader* reader) override {
    msg::SensorSample s;
    SampleInfo info;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || s.vehicle_id() != o_.vehicle) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      // Counts frames, not samples: a frame the sim republishes while it holds (until it has
      // matched our writer; 17 copies seen on a loaded machine) is answered again but counts once.
      if (o_.silent_after >= 0 && frames_answered_ >= o_.silent_after) continue;
      if (!have_ref_ && (s.new_mask() & msg::SENSOR_BARO)) {
        h_ref_ = s.pressure_altitude_m();
        have_ref_ = true;
      }
      double coll = evtol::deg_to_rad(o_.collective_deg);
      if (!std::isnan(o_.climb_to) && have_ref_) {
        const double h = s.pressure_altitude_m() - h_ref_;
        const double climb = -s.gnss_vel_ned_mps().z();
        coll += std::clamp(0.02 * (o_.climb_to - h) - 0.03 * climb, -0.05, 0.05);
      }
      const bool by_throttle = !std::isnan(o_.throttle);
      const double speed = by_throttle ? 0.0 : o_.rotor_speed;
      std::fill(controls_.rotor_speed_radps.begin(), controls_.rotor_speed_radps.end(), speed);
      if (by_throttle) std::fill(controls_.rotor_throttle.begin(), controls_.rotor_throttle.end(), o_.throttle);
      std::fill(controls_.rotor_collective_rad.begin(), controls_.rotor_collective_rad.end(), coll);
      msg::ActuatorCommand c = evtol::to_msg(controls_, o_.vehicle, s.frame(), s.sim_time_ns(), true, o_.name);
      w_->write(&c);
      ++answers_;
      if (s.frame() != last_frame_) ++frames_answered_;
      last_frame_ = s.frame();
      if (o_.exit_after >= 0 && answers_ >= o_.exit_after) {
        std::cerr << o_.name << ": crashing on purpose after " << answers_ << " answers\n";
        _exit(9);
      }
    }
  }

 private:
  Options o_;
  evtol::AircraftControls controls_;
  DataWriter* w_;
  std::mutex mutex_;
  long answers_ = 0;
  long frames_answered_ = 0;
  std::uint64_t last_frame_ = std::numeric_limits<std::uint64_t>::max();  // none answered yet
  bool have_ref_ = false;
  double h_ref_ = 0.0;
};

constexpr const char* kDescription =
    "A minimal DDS controller for tests and latency measurements: answers every SensorSample at once with an "
    "ActuatorCommand for that frame, all rotors at one speed and one collective, collective = base + kp (target - "
    "h) - kd climb_rate with --climb-to (h above the first sample's pressure altitude), else base.";

}  // namespace

int main(int argc, char** argv) {
  namespace cli = evtol::cli;
  Options o;
  cli::App app("evtol_echo_controller", kDescription, "Exit codes: 0 stopped, 1 DDS failure, 2 bad input; 9 --exit-after.");
  app.add_option("--aircraft", o.aircraft, "the aircraft file (it sizes the commands)")->required()->type_name("FILE");
  app.add_dds_domain(o.domain);
  app.add_option("--dds-profiles", o.profiles, "Fast DDS XML profiles (default: the loopback ones)")->type_name("FILE");
  app.add_option("--vehicle", o.vehicle, "vehicle_id to answer (default 1)")
      ->transform(cli::integer<std::uint32_t>())
      ->type_name("ID");
  app.add_option("--name", o.name, "DDS participant name and the commands' controller (default echo_controller)")
      ->type_name("NAME");
  app.add_option("--rotor-speed", o.rotor_speed, "every rotor's speed in rad/s (default 100)")
      ->transform(cli::number())
      ->type_name("RADPS");
  app.add_option("--throttle", o.throttle,
                 "every rotor's throttle 0..1 instead of a speed (an aircraft whose powertrain takes throttle)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--collective-deg", o.collective_deg, "the base collective in degrees (default 0)")
      ->transform(cli::number())
      ->type_name("DEG");
  app.add_option("--climb-to", o.climb_to, "hold this height in metres above the start (default: no altitude hold)")
      ->transform(cli::number())
      ->type_name("M");
  app.add_option("--exit-after", o.exit_after, "test hook: crash (_exit 9, no clean-up) after N answers")
      ->transform(cli::integer<long>(0))
      ->type_name("N");
  app.add_option("--silent-after", o.silent_after, "test hook: stop answering after N distinct frames answered (a republished frame counts once), staying connected")
      ->transform(cli::integer<long>(0))
      ->type_name("N");
  app.add_option("--wall-s", o.wall_s, "stop after S seconds of wall time (default 0: at SIGINT/SIGTERM)")
      ->transform(cli::non_negative())
      ->type_name("S");
  app.parse_or_exit(argc, argv);
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  try {
    const evtol::ActuatorLayout aircraft = evtol::load_actuator_layout(o.aircraft);
    std::unique_ptr<Echo> echo;  // outlives the participant that calls it
    evtol::dds::Participant p(o.profiles.empty() ? evtol::dds::default_profiles_file() : o.profiles, o.domain, o.name);
    DataWriter* w = p.writer(p.topic<msg::ActuatorCommandPubSubType>(evtol::dds::kActuatorsTopic),
                             evtol::dds::kActuatorsWriter);
    echo = std::make_unique<Echo>(o, aircraft, w);
    p.reader(p.topic<msg::SensorSamplePubSubType>(evtol::dds::kSensorsTopic), evtol::dds::kSensorsReader, echo.get());
    const auto t0 = std::chrono::steady_clock::now();
    while (!g_stop.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (o.wall_s > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > o.wall_s) break;
    }
  } catch (const std::exception& e) {
    std::cerr << "evtol_echo_controller: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
