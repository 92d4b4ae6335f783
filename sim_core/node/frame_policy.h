#pragma once
// The sim node's frame policy: which kind of frame comes next and in which run state, as
// a pure state machine (no DDS, no clocks, no physics), so that every rule is unit-tested
// on its own (tests/unit/frame_policy_test.cpp). The node (sim_node.cpp) asks next() once
// per loop turn, runs the frame it names, and reports back with frame_ran().
//
// The rules (sim_node.h, "Time"):
//   - paused with no STEP budget left, or the state readers asked for not yet matched:
//     an idle frame (the current frame is published again, time stands still);
//   - no controller yet: hold the initial condition, or free run on the initial controls
//     when the scenario says `no_controller: free_run`;
//   - the controller lost: lockstep holds the current frame until one is back; realtime
//     goes on (the timeout policy acts on the silence);
//   - a controller present: a lockstep or a realtime frame, per the mode.
//   - a lockstep frame whose command does not come within the scenario's timeout: the
//     timeout policy holds the last command, holds the trim controls, or stops the sim.
// Every change of run state is recorded with its reason; the node drains them
// (take_transitions) to log them and to publish SimStatus.

#include <cstdint>
#include <string>
#include <vector>

#include "sim_core/sim/scenario.h"

namespace evtol {

enum class RunState { kHolding, kRunning, kPaused, kStopped };
const char* name(RunState s);

enum class FrameAction {
  kIdle,      // publish the current frame again, wait a frame period; time does not advance
  kFreeRun,   // run a frame on the initial controls (no controller yet, policy free_run)
  kLockstep,  // publish, wait for the answer to this frame, run it
  kRealtime,  // run a frame on its wall-clock deadlines with the newest command
};

struct RunStateTransition {
  RunState from, to;
  std::string why;
};

struct FramePolicyParams {
  SimModeKind mode = SimModeKind::kLockstep;
  NoControllerPolicy no_controller = NoControllerPolicy::kHold;
  TimeoutPolicyKind timeout_policy = TimeoutPolicyKind::kHoldLast;
  std::uint64_t max_frames = 0;  // 0: no limit
};

class FramePolicy {
 public:
  explicit FramePolicy(const FramePolicyParams& p) : p_(p) {}

  // The next frame, given whether the state readers asked for are matched and whether a
  // controller (a live, matched ActuatorCommand writer) is present.
  FrameAction next(bool state_readers_ready, bool controller_present);

  // After a frame that advanced time: counts it and spends the STEP budget (pausing when
  // it is spent). Returns true when the frame limit is reached (the node stops).
  bool frame_ran();

  // Lockstep: the command for frame k did not come in time. Returns what to apply; with
  // policy stop the state becomes kStopped and exit_on_timeout() is true.
  TimeoutPolicyKind lockstep_timeout(std::uint64_t frame);
  // Realtime: the controller has been silent longer than the timeout (the node keeps
  // the frames going). Returns the policy; with stop the state becomes kStopped.
  TimeoutPolicyKind realtime_timeout(std::uint64_t frame);
  bool exit_on_timeout() const { return stopped_by_timeout_; }

  // SimControl.
  void pause() { set(RunState::kPaused, "paused"); }
  void resume();
  // STEP n frames; refused (false) unless paused.
  bool step(std::uint64_t frames);
  void set_mode(SimModeKind m) { p_.mode = m; }
  void stop(const std::string& why) { set(RunState::kStopped, why); }

  RunState state() const { return state_; }
  SimModeKind mode() const { return p_.mode; }
  TimeoutPolicyKind timeout_policy() const { return p_.timeout_policy; }
  bool ever_controlled() const { return ever_controlled_; }
  std::uint64_t frames_run() const { return frames_run_; }
  std::uint64_t step_budget() const { return step_budget_; }

  // The run-state changes since the last call, oldest first.
  std::vector<RunStateTransition> take_transitions();

 private:
  void set(RunState s, const std::string& why);

  FramePolicyParams p_;
  RunState state_ = RunState::kHolding;
  bool ever_controlled_ = false, stopped_by_timeout_ = false;
  std::uint64_t frames_run_ = 0, step_budget_ = 0;
  std::vector<RunStateTransition> transitions_;
};

}  // namespace evtol
