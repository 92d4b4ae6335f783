#pragma once
// What the adapter processes share (mavlink_adapter.cpp, can_adapter.cpp): a DDS
// participant that turns each SensorSample into bytes or frames on a wire and each answer
// from the wire into the ActuatorCommand for the frame it answers.
//
// The command writer appears with the controller's first answer on the wire: until then
// the sim sees no controller and applies its no-controller policy (hold, or free run as
// Gazebo streams sensors until PX4's first actuator message), rather than timing out on
// frames nobody behind the wire has read (docs/px4.md, "Start-up").
// Lockstep: a lockstep sim republishes the sample it waits on; a republished frame that
// has an answer gets it again, and the sample goes to the wire again only when no answer
// came within resend_ms (a lost frame, or a controller that has just connected).
// Realtime sims just stream. The link going away (hang-up, peer closed) is logged and
// counted and reopened every reconnect_ms; meanwhile the sim applies its no-command
// policy. A status line every 10 s and at exit.
//
// A Wire supplies the protocol:
//   using Link, Payload, Received;
//   std::shared_ptr<Link> open(int timeout_ms);        // throws io::LinkError
//   Payload encode(const SensorFrame&);                // these five under the bridge's lock
//   Payload again(const SensorFrame&, const Payload&);  // the same sample once more (a resend)
//   std::vector<BridgeAnswer> decode(const Received&);
//   Payload replies();                                 // what decode() has to answer, or empty
//   void reset();                                      // the sim was reset
//   std::string status() const;                        // its counters, for the status line
//   Received read(Link&, int timeout_ms);              // without the lock; throw io::LinkError
//   void write(Link&, const Payload&);
//   void lost(Link&);                                  // keep a lost link's counters (locked)
//   bool wants_state() const; void on_state(const VehicleTruth&);  // (locked)

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <spdlog/spdlog.h>

#include "evtol_msgs/actuator_commandPubSubTypes.h"
#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "evtol_msgs/vehicle_statePubSubTypes.h"
#include "common/cli.h"
#include "idl/dds_context.h"
#include "io_adapters/link/byte_link.h"
#include "io_adapters/link/impaired_link.h"
#include "io_adapters/nodes/client_args.h"
#include "idl/conversions.h"
#include "common/latency_stats.h"

namespace evtol::adapters {

// The DDS options every client has (client_args.h: domain, profiles, name, wall_s) and the
// bridge's own.
struct BridgeOptions : node::ClientOptions {
  std::string link, aircraft;
  int resend_ms = 500, reconnect_ms = 500;
  std::uint32_t vehicle = 1;
  // A bad wire on purpose (--impair-*: io_adapters/link/impaired_link.h), and what it did.
  io::LinkImpairment impair;
  std::shared_ptr<io::ImpairmentCounters> impaired = std::make_shared<io::ImpairmentCounters>();
  // The link as the wire opened it, behind the impairment when one is set.
  std::unique_ptr<io::ByteLink> wrap(std::unique_ptr<io::ByteLink> opened) const {
    if (!impair.any()) return opened;
    return std::make_unique<io::ImpairedLink>(std::move(opened), impair, impaired);
  }
};

struct BridgeAnswer {
  std::uint64_t frame = 0;
  std::int64_t sim_time_ns = 0;
  AircraftControls controls;
  bool armed = false;
};

inline std::atomic<bool> g_stop{false};

// The options every adapter has, into `o`: --link SPEC and --aircraft FILE (required),
// --vehicle, --resend-ms, --reconnect-ms and the clients' DDS options (client_args.h). The
// adapter adds its own and says what SPEC is.
inline void add_bridge_options(cli::App& app, BridgeOptions& o) {
  app.add_option("--link", o.link, "the wire to the flight controller (SPEC below)")->required()->type_name("SPEC");
  app.add_option("--aircraft", o.aircraft, "the aircraft file, for its actuators (config/aircraft/*.yaml)")
      ->required()
      ->type_name("FILE");
  app.add_option("--vehicle", o.vehicle, "vehicle_id to bridge (default 1)")
      ->transform(cli::integer<std::uint32_t>())
      ->type_name("ID");
  app.add_option("--resend-ms", o.resend_ms,
                 "lockstep: send a republished sample again after MS without an answer (default 500)")
      ->transform(cli::integer(1))
      ->type_name("MS");
  app.add_option("--reconnect-ms", o.reconnect_ms, "try to reopen a lost link every MS (default 500)")
      ->transform(cli::integer(1))
      ->type_name("MS");
  app.add_option("--impair-latency-ms", o.impair.latency_ms, "test a bad wire: delay every write by MS (default 0)")
      ->transform(cli::number(0.0, 60000.0))
      ->type_name("MS");
  app.add_option("--impair-jitter-ms", o.impair.jitter_ms, "... plus or minus up to MS, in order (default 0; <= latency)")
      ->transform(cli::number(0.0, 60000.0))
      ->type_name("MS");
  app.add_option("--impair-drop", o.impair.drop, "... drop each write with probability P (default 0)")
      ->transform(cli::number(0.0, 1.0))
      ->type_name("P");
  app.add_option("--impair-corrupt", o.impair.corrupt, "... flip a bit of each byte, both ways, with probability P (default 0)")
      ->transform(cli::number(0.0, 1.0))
      ->type_name("P");
  app.add_option("--impair-seed", o.impair.seed, "... the impairments' random seed (default 1)")
      ->transform(cli::integer<std::uint64_t>())
      ->type_name("N");
  node::add_client_options(app, o);
}

// After parsing: the impairment's settings together (the jitter within the latency).
inline void check_bridge_options(cli::App& app, const BridgeOptions& o) {
  try {
    io::check_impairment(o.impair);
  } catch (const std::invalid_argument& e) {
    app.fail(e.what());
  }
}

template <class Wire>
class HilBridge : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Link = typename Wire::Link;
  using Clock = std::chrono::steady_clock;

  // `w`: the command writer, made but not enabled (Participant::deferred_writer).
  HilBridge(const BridgeOptions& o, Wire& wire, eprosima::fastdds::dds::DataWriter* w)
      : o_(o), wire_(wire), w_(w), rtt_ms_(20000) {}

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    eprosima::fastdds::dds::SampleInfo info;
    if (reader->get_topicdescription()->get_name() == dds::kStateTopic) {
      evtol_msgs::msg::VehicleState v;
      while (reader->take_next_sample(&v, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || v.vehicle_id() != o_.vehicle) continue;
        std::lock_guard<std::mutex> lock(mutex_);
        wire_.on_state(from_msg(v));
      }
      return;
    }
    // Taking a sample, deciding what to send and the write stay together: DDS delivers
    // on more than one receive thread (one per transport, shared memory and UDP), and a
    // sample taken first but written second (frame N after N+1, or a resend of N after
    // N+1) would reach the controller as a sample from the past, which it takes for a
    // sim reset.
    std::lock_guard<std::mutex> send_order(send_mutex_);
    evtol_msgs::msg::SensorSample s;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || s.vehicle_id() != o_.vehicle) continue;
      on_sample(s);
    }
  }

  // The wire side: runs until stopped; opens and reopens the link.
  void run_link() {
    bool reported_down = false;
    while (!g_stop.load()) {
      std::shared_ptr<Link> link = current_link();
      if (!link) {
        try {
          link = wire_.open(o_.reconnect_ms);
          spdlog::info("link up: {}", link->describe());
          reported_down = false;
          std::lock_guard<std::mutex> lock(mutex_);
          link_ = link;
          if (opened_once_) ++reconnects_;
          opened_once_ = true;
        } catch (const io::LinkError& e) {
          if (!reported_down) spdlog::warn("link down: {}; retrying every {} ms", e.what(), o_.reconnect_ms);
          reported_down = true;
          std::this_thread::sleep_for(std::chrono::milliseconds(o_.reconnect_ms));
          continue;
        }
      }
      typename Wire::Received got;
      try {
        got = wire_.read(*link, 50);
      } catch (const io::LinkError& e) {
        drop_link(e.what());
        continue;
      }
      if (got.empty()) continue;
      typename Wire::Payload replies;
      std::vector<BridgeAnswer> answers;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        answers = wire_.decode(got);
        replies = wire_.replies();
      }
      // The command writer is enabled with the first answer, outside the bridge's lock: a
      // DDS receive thread may hold Fast DDS's own locks while it waits for ours in
      // on_data_available, and enabling needs them (a deadlock under load otherwise).
      if (!answers.empty() && !enabled_.load()) {
        if (w_->enable() != ReturnCode_t::RETCODE_OK) {
          spdlog::error("could not enable the command writer; the controller's answers are dropped");
          answers.clear();
        } else {
          enabled_.store(true);
          spdlog::info("the controller answered frame {}: publishing its commands", answers.front().frame);
        }
      }
      if (!answers.empty()) {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const BridgeAnswer& a : answers) answer(a);
      }
      if (replies.empty()) continue;
      try {
        std::lock_guard<std::mutex> send_order(send_mutex_);  // not amid a sample's bytes
        wire_.write(*link, replies);
      } catch (const io::LinkError& e) {
        drop_link(e.what());
      }
    }
  }

  void report_status(const char* when) {
    std::lock_guard<std::mutex> lock(mutex_);
    spdlog::info("{}: {} samples sent, {} commands published, round trip p50 {:.3f} ms p99 {:.3f} ms; {}, link "
                 "reconnects {}, write failures {}",
                 when, samples_, commands_, rtt_ms_.percentile(0.5), rtt_ms_.percentile(0.99),
                 wire_.status() + (o_.impair.any() ? "; " + o_.impaired->describe() : std::string()),
                 reconnects_, write_failures_);
  }

 private:
  std::shared_ptr<Link> current_link() {
    std::lock_guard<std::mutex> lock(mutex_);
    return link_;
  }

  void drop_link(const std::string& why) {
    spdlog::warn("link lost: {}", why);
    std::lock_guard<std::mutex> lock(mutex_);
    if (link_) wire_.lost(*link_);
    link_.reset();
  }

  // Under send_mutex_ (on_data_available).
  void on_sample(const evtol_msgs::msg::SensorSample& s) {
    std::shared_ptr<Link> link;
    typename Wire::Payload payload;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto now = Clock::now();
      if (have_sent_ && s.frame() == sent_frame_) {
        if (have_answer_ && answer_frame_ == s.frame()) {  // republished: the same answer
          w_->write(&last_command_);
          return;
        }
        if (now - sent_at_ < std::chrono::milliseconds(o_.resend_ms)) return;
        payload = wire_.again(from_msg(s), resend_);  // no answer yet: send the sample again
      } else {
        if (have_sent_ && s.frame() < sent_frame_) {
          spdlog::warn("frame {} after {}: the sim was reset", s.frame(), sent_frame_);
          wire_.reset();
          have_answer_ = false;
        }
        payload = wire_.encode(from_msg(s));
        resend_ = payload;
        sent_frame_ = s.frame();
        have_sent_ = true;
        ++samples_;
      }
      sent_at_ = now;
      link = link_;
    }
    if (!link) return;  // down: the sim's no-command policy applies
    try {
      wire_.write(*link, payload);
    } catch (const io::LinkError& e) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++write_failures_;
      }
      drop_link(e.what());
    }
  }

  // Under mutex_.
  void answer(const BridgeAnswer& a) {
    if (have_answer_ && a.frame <= answer_frame_) return;  // a duplicate answer for a frame already commanded
    last_command_ = to_msg(a.controls, o_.vehicle, a.frame, a.sim_time_ns, a.armed, o_.name);
    answer_frame_ = a.frame;
    have_answer_ = true;
    ++commands_;
    if (a.frame == sent_frame_) rtt_ms_.add(std::chrono::duration<double, std::milli>(Clock::now() - sent_at_).count());
    w_->write(&last_command_);
  }

  BridgeOptions o_;
  Wire& wire_;
  eprosima::fastdds::dds::DataWriter* w_;
  std::atomic<bool> enabled_{false};  // w_ is enabled with the first answer (run_link)
  std::mutex send_mutex_;  // taken before mutex_, never the other way round
  std::mutex mutex_;
  std::shared_ptr<Link> link_;
  typename Wire::Payload resend_;
  std::uint64_t sent_frame_ = 0, answer_frame_ = 0, reconnects_ = 0, write_failures_ = 0, samples_ = 0, commands_ = 0;
  bool have_sent_ = false, have_answer_ = false, opened_once_ = false;
  Clock::time_point sent_at_{};
  evtol_msgs::msg::ActuatorCommand last_command_;
  LatencyStats rtt_ms_;
};

// Runs the bridge until SIGINT/SIGTERM or --wall-s. Exit code: 0, or 1 on a DDS failure.
template <class Wire>
int run_bridge(const BridgeOptions& o, Wire& wire) {
  namespace fdds = eprosima::fastdds::dds;
  struct sigaction sa {};
  sa.sa_handler = [](int) { g_stop.store(true); };
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  try {
    std::unique_ptr<HilBridge<Wire>> bridge;  // outlives the participant that calls it
    std::thread link_thread;
    struct JoinOnExit {
      std::thread& t;
      ~JoinOnExit() {
        g_stop.store(true);
        if (t.joinable()) t.join();
      }
    } join{link_thread};
    {
      dds::Participant p(o.profiles.empty() ? dds::default_profiles_file() : o.profiles, o.domain, o.name);
      fdds::DataWriter* w = p.deferred_writer(p.topic<evtol_msgs::msg::ActuatorCommandPubSubType>(dds::kActuatorsTopic),
                                              dds::kActuatorsWriter);
      bridge = std::make_unique<HilBridge<Wire>>(o, wire, w);
      link_thread = std::thread([&] { bridge->run_link(); });
      if (wire.wants_state()) {
        p.reader(p.topic<evtol_msgs::msg::VehicleStatePubSubType>(dds::kStateTopic), dds::kStateReader, bridge.get());
      }
      p.reader(p.topic<evtol_msgs::msg::SensorSamplePubSubType>(dds::kSensorsTopic), dds::kSensorsReader, bridge.get());
      spdlog::info("bridging domain {} to {}", o.domain, o.link);
      const auto t0 = std::chrono::steady_clock::now();
      auto next_status = t0 + std::chrono::seconds(10);
      while (!g_stop.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        const auto now = std::chrono::steady_clock::now();
        if (now >= next_status) {
          bridge->report_status("status");
          next_status = now + std::chrono::seconds(10);
        }
        if (o.wall_s > 0 && std::chrono::duration<double>(now - t0).count() > o.wall_s) break;
      }
      g_stop.store(true);
      link_thread.join();
    }
    bridge->report_status("done");
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    g_stop.store(true);
    return 1;
  }
  return 0;
}

}  // namespace evtol::adapters
