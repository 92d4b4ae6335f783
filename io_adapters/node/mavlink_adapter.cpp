// mavlink_serial_adapter: evtol_sim's DDS topics <-> a flight controller speaking MAVLink
// v2 HIL on a serial port, a pseudo-terminal or TCP (io_adapters/link/open_link.h).
// Each SensorSample goes out as HIL_GPS (on a new fix), HIL_SENSOR, HIL_STATE_QUATERNION
// (from the latest VehicleState) and, once per sim second, SYSTEM_TIME and HEARTBEAT;
// each HIL_ACTUATOR_CONTROLS comes back as the ActuatorCommand for the frame it answers
// (io_adapters/mavlink/hil_session.h), through the YAML channel map.
//
// Lockstep: a lockstep sim republishes the sample it waits on; the adapter answers a
// republished frame it has a command for with that command again, and resends the
// sample to the wire only when no answer came for --resend-ms (a lost frame, or a
// controller that has just connected). Realtime sims just stream.
// The link going away (hang-up, peer closed) is logged and counted, and the adapter
// reopens it every --reconnect-ms; meanwhile the sim applies its no-command policy.
//
//   mavlink_serial_adapter --link SPEC --channel-map FILE --aircraft FILE [--domain N]
//       [--dds-profiles FILE] [--vehicle ID] [--name NAME] [--state-every N]
//       [--resend-ms MS] [--reconnect-ms MS] [--wall-s S] [--log-level LEVEL]
// Exit 0: stopped by a signal or --wall-s; 1: DDS failure; 2: bad input.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <spdlog/spdlog.h>

#include "evtol_msgs/actuator_commandPubSubTypes.h"
#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "evtol_msgs/vehicle_statePubSubTypes.h"
#include "idl/dds_context.h"
#include "io_adapters/link/open_link.h"
#include "io_adapters/mavlink/hil_session.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/node/conversions.h"
#include "sim_core/node/latency_stats.h"

namespace {

using namespace eprosima::fastdds::dds;
namespace msg = evtol_msgs::msg;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

struct Options {
  std::string link, channel_map, aircraft, profiles, name = "mavlink_adapter", level = "info";
  int domain = 0, state_every = 1, resend_ms = 500, reconnect_ms = 500;
  std::uint32_t vehicle = 1;
  double wall_s = 0.0;
};

class Adapter : public DataReaderListener {
 public:
  Adapter(const Options& o, evtol::mavlink::ChannelMap map, const evtol::Aircraft& aircraft, DataWriter* w)
      : o_(o), session_(std::move(map), aircraft, {o.state_every, 1.0, 1, 51}), w_(w), rtt_ms_(20000) {}

  // The DDS side: samples (and the truth for HIL_STATE_QUATERNION).
  void on_data_available(DataReader* reader) override {
    if (reader->get_topicdescription()->get_name() == evtol::dds::kStateTopic) {
      msg::VehicleState v;
      SampleInfo info;
      while (reader->take_next_sample(&v, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || v.vehicle_id() != o_.vehicle) continue;
        std::lock_guard<std::mutex> lock(mutex_);
        truth_ = evtol::from_msg(v);
      }
      return;
    }
    msg::SensorSample s;
    SampleInfo info;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || s.vehicle_id() != o_.vehicle) continue;
      on_sample(s);
    }
  }

  // The wire side: runs until stopped; opens and reopens the link.
  void run_link() {
    std::uint8_t buf[4096];
    bool reported_down = false;
    while (!g_stop.load()) {
      std::shared_ptr<evtol::io::ByteLink> link = current_link();
      if (!link) {
        try {
          link = std::shared_ptr<evtol::io::ByteLink>(evtol::io::open_link(o_.link, o_.reconnect_ms));
          spdlog::info("link up: {}", link->describe());
          reported_down = false;
          std::lock_guard<std::mutex> lock(mutex_);
          link_ = link;
          if (opened_once_) ++reconnects_;
          opened_once_ = true;
        } catch (const evtol::io::LinkError& e) {
          if (!reported_down) spdlog::warn("link down: {}; retrying every {} ms", e.what(), o_.reconnect_ms);
          reported_down = true;
          std::this_thread::sleep_for(std::chrono::milliseconds(o_.reconnect_ms));
          continue;
        }
      }
      std::size_t n = 0;
      try {
        n = link->read(buf, 50);
      } catch (const evtol::io::LinkError& e) {
        drop_link(e.what());
        continue;
      }
      if (n == 0) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      for (const evtol::mavlink::HilAnswer& a : session_.receive({buf, n})) answer(a);
    }
  }

  void report_status(const char* when) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& s = session_.stats();
    const auto& p = session_.parser_stats();
    spdlog::info("{}: {} samples sent ({} bytes), {} commands published ({} bytes received), round trip p50 {:.3f} ms "
                 "p99 {:.3f} ms; stale {}, bad {}, crc errors {}, unknown ids {}, oversize {}, v1 frames {}, skipped "
                 "bytes {}, link reconnects {}, write failures {}",
                 when, s.samples_sent, s.bytes_sent, s.answers, s.bytes_received, rtt_ms_.percentile(0.5),
                 rtt_ms_.percentile(0.99), s.stale_answers, s.bad_answers, p.crc_errors, p.unknown_messages,
                 p.oversize_payloads, p.v1_frames, p.skipped_bytes, reconnects_, write_failures_);
  }

 private:
  std::shared_ptr<evtol::io::ByteLink> current_link() {
    std::lock_guard<std::mutex> lock(mutex_);
    return link_;
  }

  void drop_link(const std::string& why) {
    spdlog::warn("link lost: {}", why);
    std::lock_guard<std::mutex> lock(mutex_);
    link_.reset();
  }

  void on_sample(const msg::SensorSample& s) {
    std::shared_ptr<evtol::io::ByteLink> link;
    std::vector<std::uint8_t> bytes;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto now = Clock::now();
      if (have_sent_ && s.frame() == sent_frame_) {
        if (have_answer_ && answer_frame_ == s.frame()) {  // republished: the same answer
          w_->write(&last_command_);
          return;
        }
        if (now - sent_at_ < std::chrono::milliseconds(o_.resend_ms)) return;
        bytes = resend_;  // no answer yet: send the sample again
      } else {
        if (have_sent_ && s.frame() < sent_frame_) {
          spdlog::warn("frame {} after {}: the sim was reset", s.frame(), sent_frame_);
          session_.reset();
          have_answer_ = false;
        }
        const evtol::SensorFrame f = evtol::from_msg(s);
        bytes = session_.encode_sample(f, truth_ ? &*truth_ : nullptr);
        resend_ = bytes;
        sent_frame_ = s.frame();
        have_sent_ = true;
      }
      sent_at_ = now;
      link = link_;
    }
    if (!link) return;  // down: the sim's no-command policy applies
    try {
      link->write(bytes);
    } catch (const evtol::io::LinkError& e) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++write_failures_;
      }
      drop_link(e.what());
    }
  }

  // Under mutex_.
  void answer(const evtol::mavlink::HilAnswer& a) {
    if (have_answer_ && a.frame <= answer_frame_) return;  // a duplicate answer for a frame already commanded
    last_command_ = evtol::to_msg(a.command.controls, o_.vehicle, a.frame, a.sim_time_ns, a.command.armed, o_.name);
    answer_frame_ = a.frame;
    have_answer_ = true;
    if (a.frame == sent_frame_) {
      rtt_ms_.add(std::chrono::duration<double, std::milli>(Clock::now() - sent_at_).count());
    }
    w_->write(&last_command_);
  }

  Options o_;
  evtol::mavlink::HilSimSession session_;
  DataWriter* w_;
  std::mutex mutex_;
  std::shared_ptr<evtol::io::ByteLink> link_;
  std::optional<evtol::VehicleTruth> truth_;
  std::vector<std::uint8_t> resend_;
  std::uint64_t sent_frame_ = 0, answer_frame_ = 0, reconnects_ = 0, write_failures_ = 0;
  bool have_sent_ = false, have_answer_ = false, opened_once_ = false;
  Clock::time_point sent_at_{};
  msg::ActuatorCommand last_command_;
  evtol::LatencyStats rtt_ms_;
};

[[noreturn]] void usage(const std::string& e) {
  std::cerr << "mavlink_serial_adapter: " << e << "\n"
            << "usage: mavlink_serial_adapter --link SPEC --channel-map FILE --aircraft FILE [--domain N]\n"
            << "         [--dds-profiles FILE] [--vehicle ID] [--name NAME] [--state-every N] [--resend-ms MS]\n"
            << "         [--reconnect-ms MS] [--wall-s S] [--log-level LEVEL]\n"
            << "  SPEC: serial:DEVICE[:BAUD] | pty:PATH | tcp-listen:HOST:PORT | tcp:HOST:PORT\n";
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const char* d = std::getenv("EVTOL_DDS_DOMAIN")) o.domain = std::atoi(d);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--link") o.link = value();
      else if (a == "--channel-map") o.channel_map = value();
      else if (a == "--aircraft") o.aircraft = value();
      else if (a == "--domain") o.domain = std::stoi(value());
      else if (a == "--dds-profiles") o.profiles = value();
      else if (a == "--vehicle") o.vehicle = static_cast<std::uint32_t>(std::stoul(value()));
      else if (a == "--name") o.name = value();
      else if (a == "--state-every") o.state_every = std::stoi(value());
      else if (a == "--resend-ms") o.resend_ms = std::stoi(value());
      else if (a == "--reconnect-ms") o.reconnect_ms = std::stoi(value());
      else if (a == "--wall-s") o.wall_s = std::stod(value());
      else if (a == "--log-level") o.level = value();
      else usage("unknown argument '" + a + "'");
    } catch (const std::logic_error&) {
      usage(a + ": expected a number");
    }
  }
  if (o.link.empty() || o.channel_map.empty() || o.aircraft.empty()) {
    usage("--link, --channel-map and --aircraft are required");
  }
  if (o.state_every < 0 || o.resend_ms < 1 || o.reconnect_ms < 1) usage("--state-every >= 0, --resend-ms and --reconnect-ms >= 1");
  spdlog::set_level(spdlog::level::from_str(o.level));
  spdlog::set_pattern("[%H:%M:%S.%e] [mavlink] [%l] %v");
  std::unique_ptr<evtol::Aircraft> aircraft;
  evtol::mavlink::ChannelMap map;
  try {
    aircraft = std::make_unique<evtol::Aircraft>(evtol::load_aircraft_file(o.aircraft));
    map = evtol::mavlink::load_channel_map(o.channel_map);
    evtol::mavlink::HilSimSession check(map, *aircraft);  // the map fits the aircraft
  } catch (const std::exception& e) {
    std::cerr << "mavlink_serial_adapter: " << e.what() << "\n";
    return 2;
  }
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  int rc = 0;
  try {
    std::unique_ptr<Adapter> adapter;  // outlives the participant that calls it
    std::thread wire;
    struct JoinOnExit {
      std::thread& t;
      ~JoinOnExit() {
        g_stop.store(true);
        if (t.joinable()) t.join();
      }
    } join_wire{wire};
    {
      evtol::dds::Participant p(o.profiles.empty() ? evtol::dds::default_profiles_file() : o.profiles, o.domain, o.name);
      DataWriter* w = p.writer(p.topic<msg::ActuatorCommandPubSubType>(evtol::dds::kActuatorsTopic),
                               evtol::dds::kActuatorsWriter);
      adapter = std::make_unique<Adapter>(o, map, *aircraft, w);
      wire = std::thread([&] { adapter->run_link(); });
      p.reader(p.topic<msg::VehicleStatePubSubType>(evtol::dds::kStateTopic), evtol::dds::kStateReader, adapter.get());
      p.reader(p.topic<msg::SensorSamplePubSubType>(evtol::dds::kSensorsTopic), evtol::dds::kSensorsReader,
               adapter.get());
      spdlog::info("bridging domain {} to {}", o.domain, o.link);
      const auto t0 = Clock::now();
      auto next_status = t0 + std::chrono::seconds(10);
      while (!g_stop.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        const auto now = Clock::now();
        if (now >= next_status) {
          adapter->report_status("status");
          next_status = now + std::chrono::seconds(10);
        }
        if (o.wall_s > 0 && std::chrono::duration<double>(now - t0).count() > o.wall_s) break;
      }
      g_stop.store(true);
      wire.join();
    }
    adapter->report_status("done");
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    g_stop.store(true);
    rc = 1;
  }
  return rc;
}
