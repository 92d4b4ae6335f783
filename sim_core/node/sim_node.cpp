#include "sim_core/node/sim_node.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "evtol_msgs/actuator_commandPubSubTypes.h"
#include "evtol_msgs/powertrain_statePubSubTypes.h"
#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "evtol_msgs/sim_controlPubSubTypes.h"
#include "evtol_msgs/sim_statusPubSubTypes.h"
#include "evtol_msgs/vehicle_statePubSubTypes.h"
#include "idl/conversions.h"
#include "idl/dds_context.h"
#include "sim_core/node/answer_window.h"
#include "sim_core/node/command_inbox.h"
#include "sim_core/node/control_inbox.h"
#include "sim_core/node/frame_clock.h"
#include "sim_core/node/frame_policy.h"
#include "sim_core/node/frame_stats.h"
#include "sim_core/node/part_timer.h"
#include "sim_core/node/peer_list.h"
#include "sim_core/sim/divergence_guard.h"
#include "sim_core/node/rejection_table.h"
#include "sim_core/node/sim_control_handler.h"
#include "sim_core/sim/simulation.h"
#include "sim_core/sim/state_log.h"

// The DDS shell of the sim node: the participant, its writers and readers, the frame loop
// and the clocks. What each frame is (FramePolicy), what a SimControl request does
// (apply_sim_control), who is on the domain (PeerList) and what is measured (FrameStats)
// live in their own files, without DDS entities.

namespace evtol {
namespace {

using namespace eprosima::fastdds::dds;
namespace msg = evtol_msgs::msg;

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

msg::RunState to_msg(RunState s) {
  switch (s) {
    case RunState::kHolding: return msg::RUN_STATE_HOLDING;
    case RunState::kRunning: return msg::RUN_STATE_RUNNING;
    case RunState::kPaused: return msg::RUN_STATE_PAUSED;
    case RunState::kStopped: return msg::RUN_STATE_STOPPED;
  }
  return msg::RUN_STATE_STOPPED;
}

class SimNode {
 public:
  SimNode(const SimNodeOptions& o, const Scenario& scenario)
      : opt_(o),
        sim_(scenario),
        layout_(actuator_layout(sim_.aircraft().params())),
        policy_(FramePolicyParams{o.mode.value_or(scenario.mode), scenario.no_controller, scenario.timeout_policy,
                                  o.max_frames}),
        answer_window_(answer_window_frames(scenario.command_timeout_s, scenario.frame_s)),
        commands_(scenario.vehicle_id, rejections_),
        controls_in_(scenario.vehicle_id, wall_ns(), rejections_) {
    const std::string profiles = o.dds_profiles.empty() ? dds::default_profiles_file() : o.dds_profiles;
    peers_.set_secure(dds::profile_is_secure(profiles));
    dds_ = std::make_unique<dds::Participant>(profiles, o.domain_id, o.participant_name, &peers_);
    sensors_w_ = dds_->writer(dds_->topic<msg::SensorSamplePubSubType>(dds::kSensorsTopic), dds::kSensorsWriter);
    state_w_ = dds_->writer(dds_->topic<msg::VehicleStatePubSubType>(dds::kStateTopic), dds::kStateWriter);
    if (sim_.aircraft().powertrain()) {  // an aircraft without one has no powertrain topic
      powertrain_w_ =
          dds_->writer(dds_->topic<msg::PowertrainStatePubSubType>(dds::kPowertrainTopic), dds::kPowertrainWriter);
    }
    status_w_ = dds_->writer(dds_->topic<msg::SimStatusPubSubType>(dds::kSimStatusTopic), dds::kStatusWriter);
    for (DataReader* r :
         {dds_->reader(dds_->topic<msg::ActuatorCommandPubSubType>(dds::kActuatorsTopic), dds::kActuatorsReader, &commands_),
          dds_->reader(dds_->topic<msg::SimControlPubSubType>(dds::kSimControlTopic), dds::kControlReader, &controls_in_)}) {
      peers_.watch(r->get_topicdescription()->get_name(), r->get_topicdescription()->get_type_name(), r->get_qos());
      if (r->get_topicdescription()->get_name() == dds::kActuatorsTopic) {
        const auto lease = r->get_qos().liveliness().lease_duration;
        verdict_ns_ = lease == eprosima::fastrtps::c_TimeInfinite
                          ? 0
                          : static_cast<std::int64_t>(lease.seconds) * 1000000000 + lease.nanosec;
      }
    }
    sim_.set_profiler(&timer_);
    last_good_ = sim_.initial_controls();
    if (!o.state_log.empty()) {
      log_ = std::fopen(o.state_log.c_str(), "w");
      if (!log_) throw std::runtime_error("cannot write the state log " + o.state_log);
      write_log_header();
    }
    spdlog::info("evtol_sim: aircraft '{}', scenario '{}', {} mode, frame {} ms x {} steps, domain {}, DDS {}",
                 sim_.aircraft().params().name, scenario.name, to_string(policy_.mode()), scenario.frame_s * 1e3,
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
    while (!stop.load() && policy_.state() != RunState::kStopped) {
      if (opt_.max_wall_s > 0.0 && static_cast<double>(monotonic_ns() - t_start) * 1e-9 > opt_.max_wall_s) {
        spdlog::info("wall-time limit reached");
        break;
      }
      handle_controls();
      if (policy_.state() == RunState::kStopped) break;
      const FrameAction action = policy_.next(state_readers_ready(), commands_.present());
      drain_transitions();
      bool ran = false;
      try {
        switch (action) {
          case FrameAction::kIdle: idle_frame(); break;
          case FrameAction::kFreeRun: free_run_frame(), ran = true; break;
          case FrameAction::kLockstep: ran = lockstep_frame(); break;
          case FrameAction::kRealtime: ran = realtime_frame(); break;
        }
      } catch (const DivergenceError& e) {
        spdlog::error("{}", e.what());
        diverged_ = true;
        policy_.stop(e.what());
        break;
      }
      if (ran) {
        const bool limit = policy_.frame_ran();
        drain_transitions();
        if (limit) {
          spdlog::info("frame limit {} reached", opt_.max_frames);
          break;
        }
      }
    }
    if (policy_.state() != RunState::kStopped) policy_.stop("stopped");
    drain_transitions();
    publish_status();
    // Let the reliable final status reach the readers before the participant goes: it
    // returns as soon as they have it, and 3 s leaves room for a loaded 2-core machine.
    status_w_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(3, 0));
    stats_.report(policy_.frames_run(), sim_.time_ns(), commands_.late());
    if (log_) std::fflush(log_);
    if (diverged_) return kSimExitDiverged;
    return policy_.exit_on_timeout() ? kSimExitTimeoutStop : kSimExitOk;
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
  // Counts its work in io_ (SimStatus: truth, sensors, publish).
  std::int64_t publish_frame_start() {
    commands_.set_frame(sim_.frame());
    highest_frame_ = std::max(highest_frame_, sim_.frame());
    const std::int64_t t0 = monotonic_ns();
    sim_.truth();  // held by the sim: the sample and the state message read it
    const std::int64_t t1 = monotonic_ns();
    const SensorFrame& sample = sim_.sensors();
    const std::int64_t t2 = monotonic_ns();
    sensor_msg_ = to_msg(sample, vehicle());
    const std::int64_t t = monotonic_ns();
    sensors_w_->write(&sensor_msg_);
    state_msg_ = to_msg(sim_.truth(), vehicle());
    state_w_->write(&state_msg_);
    if (powertrain_w_ && sim_.powertrain_truth(powertrain_truth_)) {
      to_msg(powertrain_truth_, vehicle(), powertrain_msg_);  // in place: no allocation per frame
      powertrain_w_->write(&powertrain_msg_);
    }
    io_.truth += t1 - t0;
    io_.sensors += t2 - t1;
    io_.publish += monotonic_ns() - t2;
    return t;
  }

  // Frames where time does not advance (holding, paused): publish the current frame
  // at the frame rate so late joiners see the sim, then wait a frame.
  void idle_frame() {
    last_start_ns_ = 0;    // no pacing while idle: the next realtime frame starts the jitter record afresh
    last_command_ns_ = 0;  // nor a command timeout carried over from before the idle time
    publish_frame_start();
    io_ = FrameIoNs{};  // not a timed frame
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
    write_log_row();
    record_compute(compute);
  }

  bool lockstep_frame() {
    const std::uint64_t k = sim_.frame();
    last_start_ns_ = 0;
    last_command_ns_ = 0;
    const std::int64_t t_pub = publish_frame_start();
    std::int64_t timeout_at = t_pub + static_cast<std::int64_t>(sim_.scenario().command_timeout_s * 1e9);
    bool verdict_waited = false;
    std::int64_t republish_at = t_pub + sim_.frame_ns();
    // What arrived while waiting and was not an answer, for the timeout's message.
    const auto other0 = commands_.other_vehicle();
    const std::uint64_t refused0 = stats_.bad_commands;
    std::uint64_t earlier = 0, last_earlier = 0;
    const auto received = [&] {
      const auto other = commands_.other_vehicle();
      std::string r;
      const auto add = [&](const std::string& part) { r += (r.empty() ? "" : "; ") + part; };
      if (other.first > other0.first) {
        add(std::to_string(other.first - other0.first) + " command(s) for another vehicle (last: vehicle " +
            std::to_string(other.second) + "; this sim is vehicle " + std::to_string(sim_.scenario().vehicle_id) + ")");
      }
      if (earlier > 0) {
        add(std::to_string(earlier) + " answer(s) to earlier frames (last: frame " + std::to_string(last_earlier) + ")");
      }
      if (stats_.bad_commands > refused0) {
        add(std::to_string(stats_.bad_commands - refused0) + " refused (last: " + last_rejection_ + ")");
      }
      return r.empty() ? std::string(", nothing received") : ", received and ignored: " + r;
    };
    for (;;) {
      const auto c = commands_.wait_newer(seen_, std::min(timeout_at, republish_at));
      if (c) {
        seen_ = c->sequence;
        if (!for_this_run(*c, k)) continue;
        if (c->command.answers_frame() == k) {
          // (An answer to an earlier copy of frame k, sent while holding, is no round trip.)
          if (c->received_ns >= t_pub) stats_.round_trip_ms.add(static_cast<double>(c->received_ns - t_pub) * 1e-6);
          AircraftControls u = last_good_;
          std::string error;
          if (from_msg(c->command, layout_, u, &error)) {
            note_owner(c->writer);
            last_good_ = u;
            last_controller_ = c->command.controller();
            on_fallback_ = false;
          } else {
            bad_command(*c, error);
          }
          run_steps(last_good_, nullptr);
          return true;
        }
        ++earlier;  // an answer to an earlier frame
        last_earlier = c->command.answers_frame();
        continue;
      }
      if (controls_in_.pending() || stop_->load()) return false;
      if (!commands_.present()) return false;  // back to holding
      const std::int64_t now = monotonic_ns();
      if (now >= timeout_at && !verdict_waited && verdict_ns_ > 0 && !on_fallback_) {
        // The controller is still alive to DDS but silent: it may have died within its
        // liveliness lease. Wait one lease for DDS's verdict before the timeout policy, so
        // that a controller that died leaves the frame held for the next one (which then
        // continues exactly where it answered) and only one alive but silent meets the policy.
        // Once on the fallback, the next frames' timeouts are the plain ones.
        verdict_waited = true;
        timeout_at = now + verdict_ns_;
        continue;
      }
      if (now >= timeout_at) {
        ++stats_.timeouts;
        ++stats_.missed;
        char limit[96];
        std::snprintf(limit, sizeof limit, " within %g s%s", sim_.scenario().command_timeout_s,
                      verdict_waited ? " and one liveliness lease more (the controller stays alive to DDS)" : "");
        const std::string within = "lockstep: no command for frame " + std::to_string(k) + limit + received() + ": ";
        switch (policy_.lockstep_timeout(k)) {
          case TimeoutPolicyKind::kHoldLast:
            note_fallback(within + "holding the last command");
            run_steps(last_good_, nullptr);
            return true;
          case TimeoutPolicyKind::kHoldTrim:
            note_fallback(within + "holding the trim controls");
            run_steps(sim_.initial_controls(), nullptr);
            return true;
          case TimeoutPolicyKind::kStop:
            spdlog::error("{}stopping (timeout policy 'stop')", within);
            drain_transitions();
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
      stats_.period_jitter_ms.add(static_cast<double>(std::llabs(start - last_start_ns_ - sim_.frame_ns())) * 1e-6);
    }
    last_start_ns_ = start;
    const std::int64_t frame_start = next_frame_ns_;
    t_pub_ = publish_frame_start();
    rt_frame_ = k;
    rt_round_trip_done_ = false;
    // Controller silence: the timeout policy, frames go on. A command already waiting
    // (not yet applied) counts as heard; the clock starts at the first realtime frame.
    if (auto waiting = commands_.newest_if_newer(seen_);
        waiting && heard(waiting->command.answers_frame(), k)) {
      last_command_ns_ = waiting->received_ns;
    }
    if (last_command_ns_ == 0) last_command_ns_ = start;
    if (start - last_command_ns_ > static_cast<std::int64_t>(sim_.scenario().command_timeout_s * 1e9)) {
      if (!on_fallback_) {
        ++stats_.timeouts;
        switch (policy_.realtime_timeout(k)) {
          case TimeoutPolicyKind::kHoldLast: note_fallback("realtime: command timeout, holding the last command"); break;
          case TimeoutPolicyKind::kHoldTrim:
            note_fallback("realtime: command timeout, holding the trim controls");
            last_good_ = sim_.initial_controls();
            break;
          case TimeoutPolicyKind::kStop:
            spdlog::error("realtime: stopped: command timeout at frame {}", k);
            drain_transitions();
            return false;
        }
      }
    }
    run_steps(last_good_, &frame_start);
    if (!commands_.answered(k)) ++stats_.missed;
    next_frame_ns_ = frame_start + sim_.frame_ns();
    const std::int64_t now = monotonic_ns();
    if (now > next_frame_ns_) {  // overrun: skip the frames whose start has passed
      if (stats_.overruns < 20 || stats_.overruns % 1000 == 0) {
        spdlog::warn("realtime overrun in frame {}: its steps ended {:.3f} ms after the frame's end (compute {:.3f} ms)",
                     k, static_cast<double>(now - next_frame_ns_) * 1e-6, stats_.last_ms[kComputeSteps]);
      }
      while (next_frame_ns_ < now) {
        ++stats_.overruns;
        next_frame_ns_ += sim_.frame_ns();
      }
    }
    return true;
  }

  // Realtime: a command received before a step boundary acts from that step.
  void accept(const ReceivedCommand& c) {
    seen_ = c.sequence;
    // A command for a frame the sim has not published, or a stale one, does not count as
    // heard: the timeout policy acts on a controller that sends only such commands.
    if (!for_this_run(c, rt_frame_)) return;
    last_command_ns_ = c.received_ns;
    if (c.command.answers_frame() == rt_frame_ && !rt_round_trip_done_) {
      stats_.round_trip_ms.add(static_cast<double>(c.received_ns - t_pub_) * 1e-6);
      rt_round_trip_done_ = true;
    }
    AircraftControls u = last_good_;
    std::string error;
    if (from_msg(c.command, layout_, u, &error)) {
      note_owner(c.writer);
      last_good_ = u;
      last_controller_ = c.command.controller();
      if (on_fallback_) spdlog::info("commands again from '{}'", last_controller_);
      on_fallback_ = false;
      apply(last_good_);
    } else {
      bad_command(c, error);
    }
  }

  // Exclusive ownership: the commands come from the strongest live controller; say so when
  // that changes (a standby taking over, an override).
  void note_owner(const eprosima::fastrtps::rtps::InstanceHandle_t& writer) {
    if (writer == owner_writer_ && !owner_.empty()) return;
    std::uint32_t strength = 0;
    const std::string name = peers_.writer_owner(eprosima::fastrtps::rtps::iHandle2GUID(writer), &strength);
    if (name.empty()) return;  // not discovered yet: the next command says
    owner_writer_ = writer;
    if (name != owner_) spdlog::info("commands from '{}' (ownership strength {})", name, strength);
    owner_ = name;
  }

  void apply(const AircraftControls& c) {
    sim_.set_controls(c);
    applied_ = c;
  }

  // Whether a command answers a frame of this run near frame k (answer_window.h): a stale one
  // or one for a frame never published is refused; one from before a reset is dropped.
  bool for_this_run(const ReceivedCommand& c, std::uint64_t k) {
    const AnswerAge age = answer_age(c.command.answers_frame(), k, answer_window_, highest_frame_);
    if (age == AnswerAge::kStale || age == AnswerAge::kFuture) {
      bad_command(c, answer_refusal(c.command.answers_frame(), k, answer_window_, highest_frame_));
    }
    return age == AnswerAge::kCurrent || age == AnswerAge::kEarlier;
  }
  bool heard(std::uint64_t answers_frame, std::uint64_t k) const {
    const AnswerAge age = answer_age(answers_frame, k, answer_window_, highest_frame_);
    return age == AnswerAge::kCurrent || age == AnswerAge::kEarlier;
  }

  void bad_command(const ReceivedCommand& c, const std::string& error) {
    ++stats_.bad_commands;
    rejections_.add(dds::kActuatorsTopic, c.writer, 1, error);
    message_ = "rejected command from '" + c.command.controller() + "': " + error;
    last_rejection_ = message_;
    if (stats_.bad_commands <= 5 || stats_.bad_commands % 500 == 0) {
      spdlog::error("{} (rejected so far: {})", message_, stats_.bad_commands);
    }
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
        const ControlEffect e = apply_sim_control(*c, sim_, policy_);
        if (e.reset) {
          commands_.reset_frames();
          seen_ = commands_.sequence();  // answers from before the reset are not for the new frames
          last_good_ = sim_.initial_controls();
        }
        if (e.clear_pacing) last_start_ns_ = last_command_ns_ = 0;
        drain_transitions();
        if (e.restart_clock) next_frame_ns_ = monotonic_ns();
        if (!e.message.empty()) message_ = e.message;
      } catch (const std::exception& e) {
        message_ = std::string("control request failed: ") + e.what();
        spdlog::error("{}", message_);
      }
      publish_status();
    }
  }

  // Logs the policy's run-state changes and publishes SimStatus for each.
  void drain_transitions() {
    for (const RunStateTransition& t : policy_.take_transitions()) {
      spdlog::info("run state {} -> {}: {}", name(t.from), name(t.to), t.why);
      message_ = t.why;
      publish_status();
    }
  }

  // --- status, timing, log ---

  // The frame's steps, and what io_ counted since the last record: the frame's samples
  // (republished ones too), the truth at its end and its log row.
  void record_compute(std::int64_t steps_ns) {
    stats_.record_compute(timer_, steps_ns, io_);
    io_ = FrameIoNs{};
    if (stats_.timed_frames % static_cast<std::uint64_t>(sim_.scenario().status_period_frames) == 0) publish_status();
  }

  static msg::PartTimes part_times(const std::array<double, kComputeParts>& t) {
    msg::PartTimes p;
    p.rotor_aero_ms(t[kComputeRotor]);
    p.interference_ms(t[kComputeInterference]);
    p.lattice_ms(t[kComputeLattice]);
    p.model_solution_ms(t[kComputeModelSolution]);
    p.steps_ms(t[kComputeSteps]);
    p.truth_ms(t[kComputeTruth]);
    p.sensors_ms(t[kComputeSensors]);
    p.publish_ms(t[kComputePublish]);
    p.log_ms(t[kComputeLog]);
    p.frame_ms(t[kComputeFrame]);
    return p;
  }

  void publish_status(const std::string& event = "") {
    if (!event.empty()) message_ = event;
    msg::SimStatus s;
    s.vehicle_id(vehicle());
    s.frame(sim_.frame());
    s.sim_time_ns(sim_.time_ns());
    s.run_state(to_msg(policy_.state()));
    s.mode(policy_.mode() == SimModeKind::kLockstep ? msg::SIM_MODE_LOCKSTEP : msg::SIM_MODE_REALTIME);
    s.aircraft(sim_.aircraft().params().name);
    s.scenario(sim_.scenario().name);
    s.compute_last(part_times(stats_.last_ms));
    s.compute_mean(part_times(stats_.mean_ms()));
    s.compute_max_ms(stats_.max_compute_ms);
    s.overruns(stats_.overruns);
    s.late_commands(commands_.late());
    s.missed_commands(stats_.missed);
    s.timeouts(stats_.timeouts);
    s.timeout_policy(sim_.scenario().timeout_policy == TimeoutPolicyKind::kHoldLast   ? msg::TIMEOUT_POLICY_HOLD_LAST
                     : sim_.scenario().timeout_policy == TimeoutPolicyKind::kHoldTrim ? msg::TIMEOUT_POLICY_HOLD_TRIM
                                                                                        : msg::TIMEOUT_POLICY_STOP);
    s.on_fallback(on_fallback_);
    s.round_trip_p50_ms(stats_.round_trip_ms.percentile(0.5));
    s.round_trip_p99_ms(stats_.round_trip_ms.percentile(0.99));
    s.controllers(static_cast<std::uint32_t>(std::max(0, commands_.alive())));
    s.peers(peers_.names());
    s.last_control_request(last_request_);
    s.active_faults(sim_.active_faults());
    s.message(message_);
    if (const std::uint64_t n = dds_->rejected_samples(); n != rejected_seen_) {
      rejected_seen_ = n;
      last_rejection_ = "refused sample: " + dds_->last_rejection();
    }
    s.rejected_samples(rejected_seen_);
    s.rejected_commands(stats_.bad_commands);
    s.last_rejection(last_rejection_);
    s.qos_mismatches(peers_.mismatches());
    s.command_owner(owner_);
    s.rejections(rejections_.entries([this](const eprosima::fastrtps::rtps::GUID_t& w) { return peers_.writer_owner(w); }));
    status_w_->write(&s);
  }

  void write_log_header() { write_state_log_header(log_, sim_.aircraft()); }

  // After frame k's steps: the state at the end of the frame and the controls of the frame.
  // The truth at the frame's end is computed here (the row reads it; the next frame's
  // samples reuse it) and counted as truth.
  void write_log_row() {
    const std::int64_t t0 = monotonic_ns();
    sim_.truth();
    const std::int64_t t1 = monotonic_ns();
    if (log_) write_state_log_row(log_, sim_, applied_);
    io_.truth += t1 - t0;
    io_.log += monotonic_ns() - t1;
  }

  std::uint32_t vehicle() const { return sim_.scenario().vehicle_id; }

  SimNodeOptions opt_;
  Simulation sim_;
  const ActuatorLayout layout_;  // the sim aircraft's actuators: what a command must match
  FramePolicy policy_;
  const std::uint64_t answer_window_;  // frames a command may be behind (answer_window.h)
  std::uint64_t highest_frame_ = 0;    // the highest frame published since the start (resets too)
  RejectionTable rejections_;          // before the inboxes, which fill it
  CommandInbox commands_;
  ControlInbox controls_in_;
  PeerList peers_;
  std::unique_ptr<dds::Participant> dds_;
  DataWriter* sensors_w_ = nullptr;
  DataWriter* state_w_ = nullptr;
  DataWriter* powertrain_w_ = nullptr;  // null without a powertrain
  DataWriter* status_w_ = nullptr;
  msg::SensorSample sensor_msg_;
  msg::VehicleState state_msg_;
  PowertrainTruth powertrain_truth_;
  msg::PowertrainState powertrain_msg_;
  PartTimer timer_;
  FrameIoNs io_;  // the current frame's work besides its steps (record_compute)
  AircraftControls last_good_, applied_;
  std::string last_controller_, message_, last_rejection_;
  std::uint64_t rejected_seen_ = 0;  // refused samples (dds::Participant) at the last status
  std::string owner_;                 // the participant whose commands the sim applies
  eprosima::fastrtps::rtps::InstanceHandle_t owner_writer_;
  FrameStats stats_;
  bool on_fallback_ = false, rt_round_trip_done_ = false;
  bool readers_reached_ = false;
  bool diverged_ = false;
  std::int64_t verdict_ns_ = 0;  // the command reader's liveliness lease (0: infinite)
  std::uint64_t seen_ = 0, idle_count_ = 0, rt_frame_ = 0;
  std::uint32_t last_request_ = 0;
  std::int64_t next_frame_ns_ = 0, last_start_ns_ = 0, last_command_ns_ = 0, t_pub_ = 0;
  std::FILE* log_ = nullptr;
  const std::atomic<bool>* stop_ = nullptr;
};

}  // namespace

int run_sim_node(const SimNodeOptions& options, const std::atomic<bool>& stop) {
  try {
    Scenario scenario = load_scenario_file(options.scenario_file);
    scenario.interference_off = options.interference_off;
    if (!options.turbulence.empty()) set_turbulence(scenario, options.turbulence, options.turbulence_seed);
    SimNode node(options, scenario);
    return node.run(stop);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kSimExitError;
  }
}

}  // namespace evtol
