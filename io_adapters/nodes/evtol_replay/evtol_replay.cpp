// evtol_replay: plays a recording's actuator commands back into a lockstep sim, as its
// controller, and checks the sim's state against the recorded one. For each sensor sample
// of frame k it sends the command recorded as the first answer to frame k (the same bytes);
// each frame's first VehicleState is compared byte for byte with the recorded one. Started
// against a sim with the recorded scenario, the trajectory comes out bit for bit the same
// (the sim is deterministic given its commands).
//
//   evtol_replay --in FILE.mcap [--domain N] [--dds-profiles FILE] [--vehicle ID]
//                [--name NAME] [--wall-s S] [--log-level LEVEL]
// It ends when the sim reaches the frame after the last recorded command or reports that
// it stopped. Exit 0: every compared state identical; 3: a state differed (the first one is logged)
// or none could be compared; 1: DDS failure, or --wall-s or a signal came first (incomplete);
// 2: bad input (file).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <spdlog/spdlog.h>

#include "common/cli.h"
#include "evtol_msgs/actuator_commandPubSubTypes.h"
#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "evtol_msgs/sim_statusPubSubTypes.h"
#include "evtol_msgs/vehicle_statePubSubTypes.h"
#include "idl/dds_context.h"
#include "io_adapters/nodes/client_args.h"
#include "io_adapters/recording/cdr_codec.h"
#include "io_adapters/recording/evtol_topics.h"
#include "io_adapters/recording/mcap_reader.h"

namespace {

using namespace eprosima::fastdds::dds;
using evtol_msgs::msg::ActuatorCommand;
using evtol_msgs::msg::ActuatorCommandPubSubType;
using evtol_msgs::msg::SensorSample;
using evtol_msgs::msg::VehicleState;
using evtol_msgs::msg::VehicleStatePubSubType;
std::atomic<bool> g_stop{false};

struct Options {
  evtol::node::ClientOptions c = evtol::node::client_defaults("evtol_replay");
  std::string in;
  std::uint32_t vehicle = 1;
};

// What the replay needs from a recording, for one vehicle.
struct Recording {
  std::map<std::uint64_t, ActuatorCommand> commands;         // frame -> first answer
  std::map<std::uint64_t, std::vector<std::uint8_t>> states;  // frame -> first state's bytes
  bool complete = false;
  std::string stopped;  // McapContents::stopped
};

const evtol::recording::McapChannel& cdr_channel(const evtol::recording::McapContents& c, const std::string& file,
                                                 const char* topic) {
  const auto* ch = c.channel(topic);
  if (!ch) {
    throw evtol::recording::McapError(file + ": no channel for topic " + topic +
                                      (c.stopped.empty() ? "" : " (reading stopped at " + c.stopped + ")"));
  }
  if (ch->message_encoding != evtol::recording::kMessageEncoding) {
    throw evtol::recording::McapError(file + ": channel " + topic + " has message encoding '" + ch->message_encoding +
                                      "', expected 'cdr'");
  }
  return *ch;
}

Recording load(const std::string& file, std::uint32_t vehicle) {
  const auto c = evtol::recording::read_mcap(file);
  const auto& cmd_ch = cdr_channel(c, file, evtol::dds::kActuatorsTopic);
  const auto& state_ch = cdr_channel(c, file, evtol::dds::kStateTopic);
  Recording r;
  r.complete = c.complete;
  r.stopped = c.stopped;
  std::size_t index = 0;
  for (const auto& m : c.messages) {
    ++index;
    if (m.channel_id == cmd_ch.id) {
      ActuatorCommand cmd;
      if (!evtol::recording::from_cdr<ActuatorCommandPubSubType>(m.data, cmd)) {
        throw evtol::recording::McapError(file + ": message " + std::to_string(index) + " on " +
                                          evtol::dds::kActuatorsTopic + " is not a valid ActuatorCommand");
      }
      if (cmd.vehicle_id() == vehicle) r.commands.emplace(cmd.answers_frame(), cmd);
    } else if (m.channel_id == state_ch.id) {
      VehicleState s;
      if (!evtol::recording::from_cdr<VehicleStatePubSubType>(m.data, s)) {
        throw evtol::recording::McapError(file + ": message " + std::to_string(index) + " on " +
                                          evtol::dds::kStateTopic + " is not a valid VehicleState");
      }
      if (s.vehicle_id() == vehicle) r.states.emplace(s.frame(), m.data);
    }
  }
  if (r.commands.empty()) {
    throw evtol::recording::McapError(file + ": no ActuatorCommand for vehicle " + std::to_string(vehicle) + " on " +
                                      evtol::dds::kActuatorsTopic);
  }
  return r;
}

class Replayer : public DataReaderListener {
 public:
  Replayer(const Recording& rec, std::uint32_t vehicle) : rec_(rec), vehicle_(vehicle), last_(rec.commands.rbegin()->first) {}
  void set_writer(DataWriter* w) { writer_ = w; }

  // Sensor samples: answer with the recorded command; state: compare.
  void on_data_available(DataReader* reader) override {
    if (reader->get_topicdescription()->get_name() == evtol::dds::kSensorsTopic) {
      SensorSample s;
      SampleInfo info;
      while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || s.vehicle_id() != vehicle_) continue;
        const auto it = rec_.commands.find(s.frame());
        if (it != rec_.commands.end()) {
          ActuatorCommand c = it->second;
          writer_->write(&c);
          ++sent_;
        }
        if (s.frame() > last_) done_.store(true);
      }
    } else if (reader->get_topicdescription()->get_name() == evtol::dds::kSimStatusTopic) {
      // A sim that stops (its frame limit) after our commands also ends the replay.
      evtol_msgs::msg::SimStatus st;
      SampleInfo info;
      while (reader->take_next_sample(&st, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data && st.vehicle_id() == vehicle_ && sent_.load() > 0 &&
            st.run_state() == evtol_msgs::msg::RUN_STATE_STOPPED) {
          done_.store(true);
        }
      }
    } else {
      VehicleState v;
      SampleInfo info;
      while (reader->take_next_sample(&v, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || v.vehicle_id() != vehicle_) continue;
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = rec_.states.find(v.frame());
        if (it == rec_.states.end()) continue;
        if (!seen_.emplace(v.frame()).second) continue;  // a republished frame (seen_ holds recorded frames only)
        ++compared_;
        const auto bytes = evtol::recording::to_cdr<VehicleStatePubSubType>(v);
        if (bytes == it->second) {
          ++identical_;
        } else if (first_difference_.empty()) {
          VehicleState want;
          evtol::recording::from_cdr<VehicleStatePubSubType>(it->second, want);
          std::size_t b = 0;
          while (b < bytes.size() && b < it->second.size() && bytes[b] == it->second[b]) ++b;
          first_difference_ = "frame " + std::to_string(v.frame()) + ": state differs from the recording at byte " +
                              std::to_string(b) + " (north " + std::to_string(v.position_ned_m().x()) + " m, recorded " +
                              std::to_string(want.position_ned_m().x()) + " m)";
        }
      }
    }
  }
  bool done() const { return done_.load(); }
  std::uint64_t last_frame() const { return last_; }
  std::uint64_t sent() const { return sent_.load(); }
  std::uint64_t compared() {
    std::lock_guard<std::mutex> lock(mutex_);
    return compared_;
  }
  std::uint64_t identical() {
    std::lock_guard<std::mutex> lock(mutex_);
    return identical_;
  }
  std::string first_difference() {
    std::lock_guard<std::mutex> lock(mutex_);
    return first_difference_;
  }

 private:
  const Recording& rec_;
  std::uint32_t vehicle_;
  std::uint64_t last_;
  DataWriter* writer_ = nullptr;
  std::atomic<bool> done_{false};
  std::atomic<std::uint64_t> sent_{0};
  std::mutex mutex_;
  std::set<std::uint64_t> seen_;
  std::uint64_t compared_ = 0, identical_ = 0;
  std::string first_difference_;
};

constexpr const char* kDescription =
    "Plays a recording's actuator commands back into a lockstep sim, as its controller, and checks the sim's "
    "state against the recorded one, byte for byte. It ends when the sim reaches the frame after the last "
    "recorded command or reports that it stopped.";

constexpr const char* kFooter =
    "Exit codes: 0 every compared state identical; 3 a state differed (the first one is logged) or none could "
    "be compared; 1 DDS failure, or --wall-s or a signal came first (incomplete); 2 bad input (file).";

}  // namespace

int main(int argc, char** argv) {
  Options o;
  evtol::cli::App app("evtol_replay", kDescription, kFooter);
  app.add_option("--in", o.in, "the MCAP recording (evtol_record's)")->required()->type_name("FILE.mcap");
  app.add_option("--vehicle", o.vehicle, "vehicle_id to replay (default 1)")
      ->transform(evtol::cli::integer<std::uint32_t>())
      ->type_name("ID");
  evtol::node::add_client_options(app, o.c);
  app.parse_or_exit(argc, argv);
  spdlog::set_pattern("[%H:%M:%S.%e] [evtol_replay] [%l] %v");
  Recording rec;
  try {
    rec = load(o.in, o.vehicle);
  } catch (const std::exception& e) {
    std::cerr << "evtol_replay: " << e.what() << "\n";
    return 2;
  }
  if (!rec.complete) {
    spdlog::warn("{}: the recording ends early ({}); replaying what is there", o.in,
                 rec.stopped.empty() ? "no closing magic" : rec.stopped);
  }
  evtol::node::stop_on_signals(g_stop);
  auto replayer = std::make_unique<Replayer>(rec, o.vehicle);
  bool timed_out = false;
  try {
    namespace dds = evtol::dds;
    dds::Participant p(o.c.profiles_file(), o.c.domain, o.c.name);
    replayer->set_writer(p.writer(p.topic<ActuatorCommandPubSubType>(dds::kActuatorsTopic), dds::kActuatorsWriter));
    p.reader(p.topic<VehicleStatePubSubType>(dds::kStateTopic), dds::kStateReader, replayer.get());
    p.reader(p.topic<evtol_msgs::msg::SensorSamplePubSubType>(dds::kSensorsTopic), dds::kSensorsReader, replayer.get());
    p.reader(p.topic<evtol_msgs::msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusReader, replayer.get());
    spdlog::info("replaying {} commands (frames {}..{}) from {} on domain {}; {} recorded states to compare",
                 rec.commands.size(), rec.commands.begin()->first, replayer->last_frame(), o.in, o.c.domain,
                 rec.states.size());
    timed_out = evtol::node::wait_for_stop(g_stop, o.c.wall_s, [&] { return replayer->done(); });
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last frame's state
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  const std::uint64_t compared = replayer->compared(), identical = replayer->identical();
  spdlog::info("done: {} commands sent; states compared {} of {} recorded, identical {}", replayer->sent(), compared,
               rec.states.size(), identical);
  if (!replayer->first_difference().empty()) spdlog::error("{}", replayer->first_difference());
  if (timed_out) {
    spdlog::error("--wall-s {} passed before the sim reached frame {}", o.c.wall_s, replayer->last_frame() + 1);
    return 1;
  }
  if (compared == 0 || identical != compared) return 3;
  if (g_stop.load()) {
    spdlog::error("stopped by a signal before the sim reached frame {}: the replay is incomplete", replayer->last_frame() + 1);
    return 1;
  }
  return 0;
}
