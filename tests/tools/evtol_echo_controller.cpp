// A minimal DDS controller for tests and latency measurements: it answers every
// SensorSample at once with an ActuatorCommand for that frame. Its law is a pure
// function of the sample (so a repeated sample gets the same answer and lockstep
// runs stay deterministic): all rotors at one speed and one collective,
//   collective = base + kp (target - h) - kd * climb_rate,
// with h the pressure altitude above the first sample's and the climb rate from
// GNSS; without --climb-to, collective = base. Test hooks: --exit-after N answers
// and crash (_exit, no clean-up), --silent-after N answers and stay connected.
//
//   evtol_echo_controller --aircraft FILE [--domain N] [--name NAME] [--rotor-speed RADPS]
//       [--collective-deg DEG] [--climb-to M] [--exit-after N] [--silent-after N] [--wall-s S]

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "common/program_info.h"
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
      if (o_.silent_after >= 0 && answers_ >= o_.silent_after) continue;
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
      std::fill(controls_.rotor_speed_radps.begin(), controls_.rotor_speed_radps.end(), o_.rotor_speed);
      std::fill(controls_.rotor_collective_rad.begin(), controls_.rotor_collective_rad.end(), coll);
      msg::ActuatorCommand c = evtol::to_msg(controls_, o_.vehicle, s.frame(), s.sim_time_ns(), true, o_.name);
      w_->write(&c);
      ++answers_;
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
  bool have_ref_ = false;
  double h_ref_ = 0.0;
};

constexpr const char* kUsage =
    "usage: evtol_echo_controller --aircraft FILE [--domain N] [--dds-profiles FILE] [--vehicle ID] [--name NAME]\n"
    "           [--rotor-speed RADPS] [--collective-deg DEG] [--climb-to M] [--exit-after N] [--silent-after N]\n"
    "           [--wall-s S]\n"
    "       evtol_echo_controller --help | --version\n";

[[noreturn]] void usage(const std::string& e) {
  std::cerr << "evtol_echo_controller: " << e << "\n" << kUsage;
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  evtol::program::handle_standard_flags(argc, argv, "evtol_echo_controller", kUsage);
  Options o;
  if (const char* d = std::getenv("EVTOL_DDS_DOMAIN")) o.domain = std::atoi(d);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--aircraft") o.aircraft = value();
      else if (a == "--domain") o.domain = std::stoi(value());
      else if (a == "--dds-profiles") o.profiles = value();
      else if (a == "--name") o.name = value();
      else if (a == "--vehicle") o.vehicle = static_cast<std::uint32_t>(std::stoul(value()));
      else if (a == "--rotor-speed") o.rotor_speed = std::stod(value());
      else if (a == "--collective-deg") o.collective_deg = std::stod(value());
      else if (a == "--climb-to") o.climb_to = std::stod(value());
      else if (a == "--exit-after") o.exit_after = std::stol(value());
      else if (a == "--silent-after") o.silent_after = std::stol(value());
      else if (a == "--wall-s") o.wall_s = std::stod(value());
      else usage("unknown argument '" + a + "'");
    } catch (const std::logic_error&) {  // std::sto* on a value that is not a number
      usage(a + ": expected a number");
    }
  }
  if (o.aircraft.empty()) usage("--aircraft is required (it sizes the commands)");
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
