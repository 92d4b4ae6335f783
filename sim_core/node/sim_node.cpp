#include "sim_core/node/sim_node.h"

#include "sim_core/sim/state_log.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fastdds/dds/core/status/LivelinessChangedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <spdlog/spdlog.h>

#include "evtol_msgs/actuator_commandPubSubTypes.h"
#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "evtol_msgs/sim_controlPubSubTypes.h"
#include "evtol_msgs/sim_statusPubSubTypes.h"
#include "evtol_msgs/vehicle_statePubSubTypes.h"
#include "idl/dds_context.h"
#include "common/config_node.h"
#include "idl/conversions.h"
#include "sim_core/node/frame_clock.h"
#include "common/latency_stats.h"
#include "sim_core/sim/simulation.h"

namespace evtol {
namespace {

using namespace eprosima::fastdds::dds;
namespace msg = evtol_msgs::msg;

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// --- DDS callbacks (Fast DDS threads): they only queue, the main loop acts ---------

struct ReceivedCommand {
  msg::ActuatorCommand command;
  std::int64_t received_ns = 0;
  std::uint64_t sequence = 0;
};

class CommandInbox : public DataReaderListener {
 public:
  explicit CommandInbox(std::uint32_t vehicle) : vehicle_(vehicle) {}

  void on_data_available(DataReader* reader) override {
    msg::ActuatorCommand c;
    SampleInfo info;
    while (reader->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || c.vehicle_id() != vehicle_) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      // Late: the first answer to a frame that is already over. Repeated answers to a frame
      // (a controller answers each republished frame while the sim holds) are not late.
      const std::uint64_t slot = c.answers_frame() % kAnsweredRing;
      if (c.answers_frame() < frame_now_ && answered_[slot] != c.answers_frame() + 1) ++late_;
      latest_.command = c;
      latest_.received_ns = monotonic_ns();
      latest_.sequence = ++sequence_;
      answered_[slot] = c.answers_frame() + 1;
      cv_.notify_all();
    }
  }
  void on_liveliness_changed(DataReader*, const LivelinessChangedStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex_);
    alive_ = s.alive_count;
    ++presence_generation_;
    cv_.notify_all();
  }
  void on_subscription_matched(DataReader*, const SubscriptionMatchedStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex_);
    matched_ = s.current_count;
    ++presence_generation_;
    cv_.notify_all();
  }

  // Waits (for idle frames) until the set of controllers changes or deadline_ns; never
  // wakes for commands, so a held or paused sim does not spin on unread answers.
  void wait_presence_change(std::uint64_t generation, std::int64_t deadline_ns) {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::int64_t wait = std::max<std::int64_t>(0, deadline_ns - monotonic_ns());
    cv_.wait_for(lock, std::chrono::nanoseconds(wait), [&] { return presence_generation_ != generation; });
  }
  std::uint64_t presence_generation() {
    std::lock_guard<std::mutex> lock(mutex_);
    return presence_generation_;
  }
  std::uint64_t sequence() {
    std::lock_guard<std::mutex> lock(mutex_);
    return sequence_;
  }

  // Waits until a command newer than `after` arrives, or deadline_ns passes, or the
  // writer set changes; returns the newest command if it is newer than `after`.
  std::optional<ReceivedCommand> wait_newer(std::uint64_t after, std::int64_t deadline_ns) {
    std::unique_lock<std::mutex> lock(mutex_);
    const int alive0 = alive_;
    const std::int64_t wait = std::max<std::int64_t>(0, deadline_ns - monotonic_ns());
    cv_.wait_for(lock, std::chrono::nanoseconds(wait),
                 [&] { return sequence_ > after || alive_ != alive0; });
    if (sequence_ > after) return latest_;
    return std::nullopt;
  }
  std::optional<ReceivedCommand> newest_if_newer(std::uint64_t after) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (sequence_ > after) return latest_;
    return std::nullopt;
  }
  bool answered(std::uint64_t frame) {
    std::lock_guard<std::mutex> lock(mutex_);
    return answered_[frame % kAnsweredRing] == frame + 1;
  }
  void set_frame(std::uint64_t f) {
    std::lock_guard<std::mutex> lock(mutex_);
    frame_now_ = f;
  }
  void reset_frames() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::fill(std::begin(answered_), std::end(answered_), 0);
    frame_now_ = 0;
  }
  bool present() {
    std::lock_guard<std::mutex> lock(mutex_);
    return matched_ > 0 && alive_ > 0;
  }
  int alive() {
    std::lock_guard<std::mutex> lock(mutex_);
    return alive_;
  }
  std::uint64_t late() {
    std::lock_guard<std::mutex> lock(mutex_);
    return late_;
  }

 private:
  static constexpr std::size_t kAnsweredRing = 64;
  std::uint32_t vehicle_;
  std::mutex mutex_;
  std::condition_variable cv_;
  ReceivedCommand latest_;
  std::uint64_t sequence_ = 0, late_ = 0, frame_now_ = 0, presence_generation_ = 0;
  std::uint64_t answered_[kAnsweredRing] = {};
  int alive_ = 0, matched_ = 0;
};

class ControlInbox : public DataReaderListener {
 public:
  ControlInbox(std::uint32_t vehicle, std::int64_t start_wall_ns) : vehicle_(vehicle), start_(start_wall_ns) {}
  void on_data_available(DataReader* reader) override {
    msg::SimControl c;
    SampleInfo info;
    while (reader->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || c.vehicle_id() != vehicle_) continue;
      // Requests made before this sim started (kept by transient-local durability
      // for late joiners) are history, not orders.
      const std::int64_t stamp = static_cast<std::int64_t>(info.source_timestamp.seconds()) * 1000000000LL +
                                 info.source_timestamp.nanosec();
      if (stamp < start_) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(c);
    }
  }
  std::optional<msg::SimControl> pop() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty()) return std::nullopt;
    msg::SimControl c = queue_.front();
    queue_.pop_front();
    return c;
  }
  bool pending() {
    std::lock_guard<std::mutex> lock(mutex_);
    return !queue_.empty();
  }

 private:
  std::uint32_t vehicle_;
  std::int64_t start_;
  std::mutex mutex_;
  std::deque<msg::SimControl> queue_;
};

// The other participants in the domain, by name, for SimStatus.peers and the log. With DDS
// Security on, a participant counts once it is both discovered and authenticated: Fast DDS
// reports the discovery of a participant that then fails authentication (one with an
// identity from another CA, or none) too, and such a peer is refused, not joined.
class PeerList : public DomainParticipantListener {
 public:
  void set_secure(bool secure) { secure_ = secure; }
  void on_participant_discovery(DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    const std::string key = guid_key(info.info.m_guid);
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == Info::DISCOVERED_PARTICIPANT || info.status == Info::CHANGED_QOS_PARTICIPANT) {
      seen_[key] = info.info.m_participantName.to_string();
      if (!secure_ || authorized_.count(key)) join(key);
    } else {
      auto it = peers_.find(key);
      if (it != peers_.end()) {
        spdlog::info("peer left: {}", it->second);
        peers_.erase(it);
      }
      seen_.erase(key);
      authorized_.erase(key);
    }
  }
#if HAVE_SECURITY
  void onParticipantAuthentication(DomainParticipant*, eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
    const std::string key = guid_key(info.guid);
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == Info::AUTHORIZED_PARTICIPANT) {
      authorized_.insert(key);
      if (seen_.count(key)) join(key);
    } else {
      const auto it = seen_.find(key);
      spdlog::warn("peer refused: {}: it failed DDS Security authentication", it != seen_.end() ? it->second : key);
    }
  }
#endif
  std::vector<std::string> names() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> v;
    for (const auto& [k, n] : peers_) v.push_back(n);
    std::sort(v.begin(), v.end());
    return v;
  }

 private:
  static std::string guid_key(const eprosima::fastrtps::rtps::GUID_t& guid) {
    std::ostringstream key;
    key << guid;
    return key.str();
  }
  void join(const std::string& key) {  // under mutex_
    const bool is_new = peers_.find(key) == peers_.end();
    peers_[key] = seen_[key];
    if (is_new) spdlog::info("peer joined: {}", peers_[key]);
  }
  std::mutex mutex_;
  bool secure_ = false;
  std::map<std::string, std::string> peers_, seen_;  // GUID -> name: counted, discovered
  std::set<std::string> authorized_;
};

// --- Table 5 timing: the library calls enter(part); the clock lives here ------------

class PartTimer : public DerivativeProfiler {
 public:
  void enter(ModelPart part) override {
    const std::int64_t now = monotonic_ns();
    close(now);
    current_ = static_cast<int>(part);
    since_ = now;
  }
  void stop() { close(monotonic_ns()), current_ = -1; }
  // Starts a frame's timing afresh: nothing before it (truth, waiting) is counted.
  void clear() {
    std::fill(std::begin(ns_), std::end(ns_), 0);
    current_ = -1;
  }
  std::int64_t ns(ModelPart p) const { return ns_[static_cast<int>(p)]; }

 private:
  void close(std::int64_t now) {
    if (current_ >= 0) ns_[current_] += now - since_;
  }
  int current_ = -1;
  std::int64_t since_ = 0;
  std::int64_t ns_[4] = {};
};

// --- The node ----------------------------------------------------------------------

enum class RunState { kHolding, kRunning, kPaused, kStopped };

msg::RunState to_msg(RunState s) {
  switch (s) {
    case RunState::kHolding: return msg::RUN_STATE_HOLDING;
    case RunState::kRunning: return msg::RUN_STATE_RUNNING;
    case RunState::kPaused: return msg::RUN_STATE_PAUSED;
    case RunState::kStopped: return msg::RUN_STATE_STOPPED;
  }
  return msg::RUN_STATE_STOPPED;
}

const char* name(RunState s) {
  switch (s) {
    case RunState::kHolding: return "holding";
    case RunState::kRunning: return "running";
    case RunState::kPaused: return "paused";
    case RunState::kStopped: return "stopped";
  }
  return "?";
}

class SimNode {
 public:
  SimNode(const SimNodeOptions& o, const Scenario& scenario)
      : opt_(o),
        sim_(scenario),
        layout_(actuator_layout(sim_.aircraft().params())),
        mode_(o.mode.value_or(scenario.mode)),
        commands_(scenario.vehicle_id),
        controls_in_(scenario.vehicle_id, wall_ns()),
        round_trip_ms_(4096),
        period_jitter_ms_(1 << 16) {
    const std::string profiles = o.dds_profiles.empty() ? dds::default_profiles_file() : o.dds_profiles;
    peers_.set_secure(dds::profile_is_secure(profiles));
    dds_ = std::make_unique<dds::Participant>(profiles, o.domain_id, o.participant_name, &peers_);
    sensors_w_ = dds_->writer(dds_->topic<msg::SensorSamplePubSubType>(dds::kSensorsTopic), dds::kSensorsWriter);
    state_w_ = dds_->writer(dds_->topic<msg::VehicleStatePubSubType>(dds::kStateTopic), dds::kStateWriter);
    status_w_ = dds_->writer(dds_->topic<msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusWriter);
    dds_->reader(dds_->topic<msg::ActuatorCommandPubSubType>(dds::kActuatorsTopic), dds::kActuatorsReader, &commands_);
    dds_->reader(dds_->topic<msg::SimControlPubSubType>(dds::kSimControlTopic), dds::kControlReader, &controls_in_);
    sim_.set_profiler(&timer_);
    last_good_ = sim_.initial_controls();
    if (!o.state_log.empty()) {
      log_ = std::fopen(o.state_log.c_str(), "w");
      if (!log_) throw std::runtime_error("cannot write the state log " + o.state_log);
      write_log_header();
    }
    spdlog::info("evtol_sim: aircraft '{}', scenario '{}', {} mode, frame {} ms x {} steps, domain {}, DDS {}",
                 sim_.aircraft().params().name, scenario.name, to_string(mode_), scenario.frame_s * 1e3,
                 scenario.steps_per_frame, o.domain_id, profiles);
  }

  ~SimNode() {
    if (log_) std::fclose(log_);
  }

  int run(const std::atomic<bool>& stop) {
    stop_ = &stop;
    const std::int64_t t_start = monotonic_ns();
    next_frame_ns_ = monotonic_ns();
    publish_status("started");
    while (!stop.load() && state_ != RunState::kStopped) {
      if (opt_.max_wall_s > 0.0 && static_cast<double>(monotonic_ns() - t_start) * 1e-9 > opt_.max_wall_s) {
        spdlog::info("wall-time limit reached");
        break;
      }
      handle_controls();
      if (state_ == RunState::kStopped) break;
      if (state_ == RunState::kPaused && step_budget_ == 0) {
        idle_frame();
        continue;
      }
      if (!state_readers_ready()) {  // before any controller or free-run policy: nothing runs yet
        if (state_ != RunState::kHolding) set_state(RunState::kHolding, "waiting for state readers");
        idle_frame();
        continue;
      }
      const bool controller = commands_.present();
      if (controller && !ever_controlled_) ever_controlled_ = true;
      if (!controller && (!ever_controlled_ || mode_ == SimModeKind::kLockstep)) {
        if (sim_.scenario().no_controller == NoControllerPolicy::kFreeRun && !ever_controlled_) {
          if (state_ != RunState::kPaused) set_state(RunState::kRunning, "free run on the initial controls (no controller yet)");
          free_run_frame();
          ++frames_run_;
          if (step_budget_ > 0 && --step_budget_ == 0) set_state(RunState::kPaused, "step done");
          if (opt_.max_frames && frames_run_ >= opt_.max_frames) {
            spdlog::info("frame limit {} reached", opt_.max_frames);
            break;
          }
        } else {
          set_state(RunState::kHolding, ever_controlled_ ? "controller lost: holding the current frame"
                                                         : "waiting for a controller");
          idle_frame();
        }
        continue;
      }
      if (state_ != RunState::kPaused) set_state(RunState::kRunning, "controller present");
      const bool ran = mode_ == SimModeKind::kLockstep ? lockstep_frame() : realtime_frame();
      if (ran) {
        ++frames_run_;
        if (step_budget_ > 0 && --step_budget_ == 0) set_state(RunState::kPaused, "step done");
        if (opt_.max_frames && frames_run_ >= opt_.max_frames) {
          spdlog::info("frame limit {} reached", opt_.max_frames);
          break;
        }
      }
    }
    if (state_ != RunState::kStopped) set_state(RunState::kStopped, "stopped");
    publish_status();
    // Let the reliable final status reach the readers before the participant goes: it
    // returns as soon as they have it, and 3 s leaves room for a loaded 2-core machine.
    status_w_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(3, 0));
    report();
    if (log_) std::fflush(log_);
    return exit_code_;
  }

 private:
  // --- frames ---

  // --wait-state-readers: the run starts only once that many readers of the state topic
  // are matched, so a recorder or renderer started with the sim sees it from frame 0.
  bool state_readers_ready() {
    if (opt_.wait_state_readers <= 0 || readers_reached_) return true;
    eprosima::fastdds::dds::PublicationMatchedStatus st;
    state_w_->get_publication_matched_status(st);
    if (st.current_count >= opt_.wait_state_readers) {
      spdlog::info("{} state reader(s) matched", st.current_count);
      readers_reached_ = true;
    }
    return readers_reached_;
  }

  // Returns the time the sensor sample went out (the start of a round trip).
  std::int64_t publish_frame_start() {
    commands_.set_frame(sim_.frame());
    sensor_msg_ = to_msg(sim_.sensors(), vehicle());
    const std::int64_t t = monotonic_ns();
    sensors_w_->write(&sensor_msg_);
    state_msg_ = to_msg(sim_.truth(), vehicle());
    state_w_->write(&state_msg_);
    return t;
  }

  // Frames where time does not advance (holding, paused): publish the current frame
  // at the frame rate so late joiners see the sim, then wait a frame.
  void idle_frame() {
    last_start_ns_ = 0;    // no pacing while idle: the next realtime frame starts the jitter record afresh
    last_command_ns_ = 0;  // nor a command timeout carried over from before the idle time
    publish_frame_start();
    if (++idle_count_ % static_cast<std::uint64_t>(sim_.scenario().status_period_frames) == 0) publish_status();
    next_frame_ns_ = monotonic_ns() + sim_.frame_ns();
    wait_for_commands_until(next_frame_ns_);
  }

  // Idle frames wait for the frame period, a SimControl request, a change in the set of
  // controllers or a stop, whichever comes first.
  void wait_for_commands_until(std::int64_t deadline_ns) {
    const std::uint64_t gen = commands_.presence_generation();
    while (monotonic_ns() < deadline_ns && !controls_in_.pending() && !stop_->load() &&
           commands_.presence_generation() == gen) {
      commands_.wait_presence_change(gen, std::min(deadline_ns, monotonic_ns() + 5000000));
    }
  }

  void free_run_frame() {
    sleep_until_ns(next_frame_ns_);
    next_frame_ns_ += sim_.frame_ns();
    publish_frame_start();
    run_steps(sim_.initial_controls(), nullptr);
  }

  // Runs the remaining steps of the frame with `controls`, timing the compute. In
  // realtime `commands` is consulted before each step for a newer command.
  void run_steps(const AircraftControls& controls, const std::int64_t* frame_start_ns) {
    apply(controls);
    timer_.clear();  // the part times are the steps' only
    std::int64_t compute = 0;
    for (int i = 0; i < sim_.scenario().steps_per_frame; ++i) {
      if (frame_start_ns) {
        if (i > 0) sleep_until_ns(*frame_start_ns + i * (sim_.frame_ns() / sim_.scenario().steps_per_frame));
        if (auto c = commands_.newest_if_newer(seen_)) accept(*c);
      }
      const std::int64_t t0 = monotonic_ns();
      sim_.step();
      timer_.stop();
      compute += monotonic_ns() - t0;
    }
    record_compute(compute);
    write_log_row();
  }

  bool lockstep_frame() {
    const std::uint64_t k = sim_.frame();
    last_start_ns_ = 0;
    last_command_ns_ = 0;
    const std::int64_t t_pub = publish_frame_start();
    const std::int64_t timeout_at = t_pub + static_cast<std::int64_t>(sim_.scenario().command_timeout_s * 1e9);
    std::int64_t republish_at = t_pub + sim_.frame_ns();
    for (;;) {
      const auto c = commands_.wait_newer(seen_, std::min(timeout_at, republish_at));
      if (c) {
        seen_ = c->sequence;
        if (c->command.answers_frame() == k) {
          // (An answer to an earlier copy of frame k, sent while holding, is no round trip.)
          if (c->received_ns >= t_pub) round_trip_ms_.add(static_cast<double>(c->received_ns - t_pub) * 1e-6);
          AircraftControls u = last_good_;
          std::string error;
          if (from_msg(c->command, layout_, u, &error)) {
            last_good_ = u;
            last_controller_ = c->command.controller();
            on_fallback_ = false;
          } else {
            bad_command(error);
          }
          run_steps(last_good_, nullptr);
          return true;
        }
        continue;  // an answer to an earlier frame
      }
      if (controls_in_.pending() || stop_->load()) return false;
      if (!commands_.present()) return false;  // back to holding
      const std::int64_t now = monotonic_ns();
      if (now >= timeout_at) {
        ++timeouts_;
        ++missed_;
        switch (sim_.scenario().timeout_policy) {
          case TimeoutPolicyKind::kHoldLast:
            note_fallback("lockstep: no command for frame " + std::to_string(k) + " within " +
                          std::to_string(sim_.scenario().command_timeout_s) + " s: holding the last command");
            run_steps(last_good_, nullptr);
            return true;
          case TimeoutPolicyKind::kHoldTrim:
            note_fallback("lockstep: no command for frame " + std::to_string(k) + " within " +
                          std::to_string(sim_.scenario().command_timeout_s) + " s: holding the trim controls");
            run_steps(sim_.initial_controls(), nullptr);
            return true;
          case TimeoutPolicyKind::kStop:
            spdlog::error("lockstep: no command for frame {} within {} s: stopping (timeout policy 'stop')", k,
                          sim_.scenario().command_timeout_s);
            message_ = "stopped: command timeout at frame " + std::to_string(k);
            exit_code_ = kSimExitTimeoutStop;
            set_state(RunState::kStopped, message_);
            return false;
        }
      }
      if (now >= republish_at) {
        sensors_w_->write(&sensor_msg_);  // best effort: send frame k again
        republish_at += sim_.frame_ns();
      }
    }
  }

  bool realtime_frame() {
    const std::uint64_t k = sim_.frame();
    sleep_until_ns(next_frame_ns_);
    const std::int64_t start = monotonic_ns();
    if (last_start_ns_ > 0) {
      period_jitter_ms_.add(static_cast<double>(std::llabs(start - last_start_ns_ - sim_.frame_ns())) * 1e-6);
    }
    last_start_ns_ = start;
    const std::int64_t frame_start = next_frame_ns_;
    t_pub_ = publish_frame_start();
    rt_frame_ = k;
    rt_round_trip_done_ = false;
    // Controller silence: the timeout policy, frames go on. A command already waiting
    // (not yet applied) counts as heard; the clock starts at the first realtime frame.
    if (auto waiting = commands_.newest_if_newer(seen_)) last_command_ns_ = waiting->received_ns;
    if (last_command_ns_ == 0) last_command_ns_ = start;
    if (start - last_command_ns_ > static_cast<std::int64_t>(sim_.scenario().command_timeout_s * 1e9)) {
      if (!on_fallback_) {
        ++timeouts_;
        switch (sim_.scenario().timeout_policy) {
          case TimeoutPolicyKind::kHoldLast: note_fallback("realtime: command timeout, holding the last command"); break;
          case TimeoutPolicyKind::kHoldTrim:
            note_fallback("realtime: command timeout, holding the trim controls");
            last_good_ = sim_.initial_controls();
            break;
          case TimeoutPolicyKind::kStop:
            message_ = "stopped: command timeout at frame " + std::to_string(k);
            spdlog::error("realtime: {}", message_);
            exit_code_ = kSimExitTimeoutStop;
            set_state(RunState::kStopped, message_);
            return false;
        }
      }
    }
    run_steps(last_good_, &frame_start);
    if (!commands_.answered(k)) ++missed_;
    next_frame_ns_ = frame_start + sim_.frame_ns();
    const std::int64_t now = monotonic_ns();
    if (now > next_frame_ns_) {  // overrun: skip the frames whose start has passed
      if (overruns_ < 20 || overruns_ % 1000 == 0) {
        spdlog::warn("realtime overrun in frame {}: its steps ended {:.3f} ms after the frame's end (compute {:.3f} ms)",
                     k, static_cast<double>(now - next_frame_ns_) * 1e-6, last_times_[4]);
      }
      while (next_frame_ns_ < now) {
        ++overruns_;
        next_frame_ns_ += sim_.frame_ns();
      }
    }
    return true;
  }

  // Realtime: a command received before a step boundary acts from that step.
  void accept(const ReceivedCommand& c) {
    seen_ = c.sequence;
    last_command_ns_ = c.received_ns;
    if (c.command.answers_frame() == rt_frame_ && !rt_round_trip_done_) {
      round_trip_ms_.add(static_cast<double>(c.received_ns - t_pub_) * 1e-6);
      rt_round_trip_done_ = true;
    }
    AircraftControls u = last_good_;
    std::string error;
    if (from_msg(c.command, layout_, u, &error)) {
      last_good_ = u;
      last_controller_ = c.command.controller();
      if (on_fallback_) spdlog::info("commands again from '{}'", last_controller_);
      on_fallback_ = false;
      apply(last_good_);
    } else {
      bad_command(error);
    }
  }

  void apply(const AircraftControls& c) {
    sim_.set_controls(c);
    applied_ = c;
  }

  void bad_command(const std::string& error) {
    ++bad_commands_;
    message_ = "rejected command: " + error;
    if (bad_commands_ <= 5 || bad_commands_ % 500 == 0) spdlog::error("{} (rejected so far: {})", message_, bad_commands_);
  }

  void note_fallback(const std::string& what) {
    if (!on_fallback_) spdlog::warn("{}", what);
    on_fallback_ = true;
    message_ = what;
  }

  // --- SimControl ---

  void handle_controls() {
    while (auto c = controls_in_.pop()) {
      if (c->request_id() <= last_request_ && last_request_ != 0) continue;
      last_request_ = c->request_id();
      try {
        handle(*c);
      } catch (const std::exception& e) {
        message_ = std::string("control request failed: ") + e.what();
        spdlog::error("{}", message_);
      }
      publish_status();
    }
  }

  void handle(const msg::SimControl& c) {
    switch (c.command()) {
      case msg::SIM_COMMAND_RESET:
        if (!std::isfinite(c.reset_trim_airspeed_mps()) ||
            (c.reset_trim_airspeed_mps() >= 0.0 && !(c.reset_altitude_m() > 0.0 && c.reset_altitude_m() < 20000.0))) {
          throw std::invalid_argument("RESET: trim airspeed must be finite and the altitude in (0, 20000) m");
        }
        if (c.reset_trim_airspeed_mps() < 0.0) {
          sim_.reset();
        } else {
          sim_.reset_to_trim(c.reset_trim_airspeed_mps(), c.reset_altitude_m());
        }
        commands_.reset_frames();
        seen_ = commands_.sequence();  // answers from before the reset are not for the new frames
        last_start_ns_ = last_command_ns_ = 0;
        last_good_ = sim_.initial_controls();
        message_ = "reset to frame 0";
        spdlog::info("{}", message_);
        break;
      case msg::SIM_COMMAND_PAUSE:
        set_state(RunState::kPaused, "paused");
        break;
      case msg::SIM_COMMAND_RESUME:
        step_budget_ = 0;
        last_start_ns_ = last_command_ns_ = 0;
        set_state(RunState::kRunning, "resumed");
        next_frame_ns_ = monotonic_ns();
        break;
      case msg::SIM_COMMAND_STEP:
        if (state_ != RunState::kPaused) {
          message_ = "STEP ignored: the sim is not paused";
          break;
        }
        step_budget_ = c.step_frames();
        last_start_ns_ = last_command_ns_ = 0;
        message_ = "stepping " + std::to_string(step_budget_) + " frames";
        break;
      case msg::SIM_COMMAND_SET_MODE:
        mode_ = c.mode() == msg::SIM_MODE_LOCKSTEP ? SimModeKind::kLockstep : SimModeKind::kRealtime;
        next_frame_ns_ = monotonic_ns();
        last_start_ns_ = last_command_ns_ = 0;
        message_ = std::string("mode ") + to_string(mode_);
        spdlog::info("{}", message_);
        break;
      case msg::SIM_COMMAND_INJECT_FAULT:
        if (!std::isfinite(c.fault_value())) throw std::invalid_argument("INJECT_FAULT: fault_value is not finite");
        switch (c.fault()) {
          case msg::FAULT_ROTOR_FAILURE: sim_.fail_rotor(static_cast<int>(c.fault_index())); break;
          case msg::FAULT_GNSS_OUTAGE: sim_.sensor_faults().gnss_outage = true; break;
          case msg::FAULT_AIR_DATA_BLOCKED: sim_.sensor_faults().air_data_blocked = true; break;
          case msg::FAULT_GYRO_BIAS: sim_.sensor_faults().gyro_bias_radps = c.fault_value(); break;
          default: throw std::invalid_argument("INJECT_FAULT: unknown fault kind " + std::to_string(c.fault()));
        }
        message_ = "fault injected";
        {
          std::string active;
          for (const std::string& f : sim_.active_faults()) active += (active.empty() ? "" : ", ") + f;
          spdlog::warn("{}: now active: {}", message_, active);
        }
        break;
      case msg::SIM_COMMAND_CLEAR_FAULTS:
        sim_.clear_faults();
        message_ = "faults cleared";
        break;
      case msg::SIM_COMMAND_STOP:
        set_state(RunState::kStopped, "stop requested");
        break;
      default:
        throw std::invalid_argument("unknown SimControl command " + std::to_string(c.command()));
    }
  }

  void set_state(RunState s, const std::string& why) {
    if (s == state_) return;
    spdlog::info("run state {} -> {}: {}", name(state_), name(s), why);
    state_ = s;
    message_ = why;
    publish_status();
  }

  // --- status, timing, log ---

  void record_compute(std::int64_t frame_ns) {
    const double rotor = static_cast<double>(timer_.ns(ModelPart::kRotorAero)) * 1e-6;
    const double interf = static_cast<double>(timer_.ns(ModelPart::kInterference)) * 1e-6;
    const double lattice = static_cast<double>(timer_.ns(ModelPart::kLattice)) * 1e-6;
    const double total = static_cast<double>(frame_ns) * 1e-6;
    last_times_ = {rotor, interf, lattice, std::max(0.0, total - rotor - interf - lattice), total};
    for (int i = 0; i < 5; ++i) sum_times_[i] += last_times_[i];
    ++timed_frames_;
    max_compute_ms_ = std::max(max_compute_ms_, total);
    if (timed_frames_ % static_cast<std::uint64_t>(sim_.scenario().status_period_frames) == 0) publish_status();
  }

  static msg::PartTimes part_times(const std::array<double, 5>& t) {
    msg::PartTimes p;
    p.rotor_aero_ms(t[0]);
    p.interference_ms(t[1]);
    p.lattice_ms(t[2]);
    p.model_solution_ms(t[3]);
    p.frame_ms(t[4]);
    return p;
  }

  void publish_status(const std::string& event = "") {
    if (!event.empty()) message_ = event;
    msg::SimStatus s;
    s.vehicle_id(vehicle());
    s.frame(sim_.frame());
    s.sim_time_ns(sim_.time_ns());
    s.run_state(to_msg(state_));
    s.mode(mode_ == SimModeKind::kLockstep ? msg::SIM_MODE_LOCKSTEP : msg::SIM_MODE_REALTIME);
    s.aircraft(sim_.aircraft().params().name);
    s.scenario(sim_.scenario().name);
    s.compute_last(part_times(last_times_));
    std::array<double, 5> mean{};
    if (timed_frames_) {
      for (int i = 0; i < 5; ++i) mean[i] = sum_times_[i] / static_cast<double>(timed_frames_);
    }
    s.compute_mean(part_times(mean));
    s.compute_max_ms(max_compute_ms_);
    s.overruns(overruns_);
    s.late_commands(commands_.late());
    s.missed_commands(missed_);
    s.timeouts(timeouts_);
    s.timeout_policy(sim_.scenario().timeout_policy == TimeoutPolicyKind::kHoldLast   ? msg::TIMEOUT_POLICY_HOLD_LAST
                     : sim_.scenario().timeout_policy == TimeoutPolicyKind::kHoldTrim ? msg::TIMEOUT_POLICY_HOLD_TRIM
                                                                                        : msg::TIMEOUT_POLICY_STOP);
    s.on_fallback(on_fallback_);
    s.round_trip_p50_ms(round_trip_ms_.percentile(0.5));
    s.round_trip_p99_ms(round_trip_ms_.percentile(0.99));
    s.controllers(static_cast<std::uint32_t>(std::max(0, commands_.alive())));
    s.peers(peers_.names());
    s.last_control_request(last_request_);
    s.active_faults(sim_.active_faults());
    s.message(message_);
    status_w_->write(&s);
  }

  void report() {
    spdlog::info("frames run {}, sim time {:.3f} s; compute per frame mean {:.3f} ms (rotor aero {:.3f}, "
                 "interference {:.3f}, lattice {:.3f}, model solution {:.3f}), max {:.3f} ms",
                 frames_run_, static_cast<double>(sim_.time_ns()) * 1e-9,
                 timed_frames_ ? sum_times_[4] / static_cast<double>(timed_frames_) : 0.0,
                 timed_frames_ ? sum_times_[0] / static_cast<double>(timed_frames_) : 0.0,
                 timed_frames_ ? sum_times_[1] / static_cast<double>(timed_frames_) : 0.0,
                 timed_frames_ ? sum_times_[2] / static_cast<double>(timed_frames_) : 0.0,
                 timed_frames_ ? sum_times_[3] / static_cast<double>(timed_frames_) : 0.0, max_compute_ms_);
    spdlog::info("commands: round trip p50 {:.3f} ms p99 {:.3f} ms (n {}); late {}, missed {}, timeouts {}, "
                 "rejected {}; overruns {}",
                 round_trip_ms_.percentile(0.5), round_trip_ms_.percentile(0.99), round_trip_ms_.total(),
                 commands_.late(), missed_, timeouts_, bad_commands_, overruns_);
    if (period_jitter_ms_.count()) {
      spdlog::info("realtime frame period jitter p50 {:.3f} ms p99 {:.3f} ms max {:.3f} ms (n {})",
                   period_jitter_ms_.percentile(0.5), period_jitter_ms_.percentile(0.99), period_jitter_ms_.max(),
                   period_jitter_ms_.count());
    }
  }

  void write_log_header() { write_state_log_header(log_, sim_.aircraft()); }

  // After frame k's steps: the state at the end of the frame and the controls of the frame.
  void write_log_row() {
    if (log_) write_state_log_row(log_, sim_, applied_);
  }

  std::uint32_t vehicle() const { return sim_.scenario().vehicle_id; }

  SimNodeOptions opt_;
  Simulation sim_;
  const ActuatorLayout layout_;  // the sim aircraft's actuators: what a command must match
  SimModeKind mode_;
  CommandInbox commands_;
  ControlInbox controls_in_;
  PeerList peers_;
  std::unique_ptr<dds::Participant> dds_;
  DataWriter* sensors_w_ = nullptr;
  DataWriter* state_w_ = nullptr;
  DataWriter* status_w_ = nullptr;
  msg::SensorSample sensor_msg_;
  msg::VehicleState state_msg_;
  PartTimer timer_;
  AircraftControls last_good_, applied_;
  std::string last_controller_, message_;
  RunState state_ = RunState::kHolding;
  bool ever_controlled_ = false, on_fallback_ = false, rt_round_trip_done_ = false;
  bool readers_reached_ = false;
  std::uint64_t seen_ = 0, frames_run_ = 0, idle_count_ = 0, step_budget_ = 0, rt_frame_ = 0;
  std::uint64_t overruns_ = 0, missed_ = 0, timeouts_ = 0, bad_commands_ = 0, timed_frames_ = 0;
  std::uint32_t last_request_ = 0;
  std::int64_t next_frame_ns_ = 0, last_start_ns_ = 0, last_command_ns_ = 0, t_pub_ = 0;
  std::array<double, 5> last_times_{}, sum_times_{};
  double max_compute_ms_ = 0.0;
  LatencyStats round_trip_ms_, period_jitter_ms_;
  std::FILE* log_ = nullptr;
  int exit_code_ = kSimExitOk;
  const std::atomic<bool>* stop_ = nullptr;
};

}  // namespace

int run_sim_node(const SimNodeOptions& options, const std::atomic<bool>& stop) {
  try {
    Scenario scenario = load_scenario_file(options.scenario_file);
    scenario.interference_off = options.interference_off;
    SimNode node(options, scenario);
    return node.run(stop);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kSimExitError;
  }
}

}  // namespace evtol
