#include "sim_core/node/frame_policy.h"

namespace evtol {

const char* name(RunState s) {
  switch (s) {
    case RunState::kHolding: return "holding";
    case RunState::kRunning: return "running";
    case RunState::kPaused: return "paused";
    case RunState::kStopped: return "stopped";
  }
  return "?";
}

FrameAction FramePolicy::next(bool state_readers_ready, bool controller_present) {
  if (state_ == RunState::kPaused && step_budget_ == 0) return FrameAction::kIdle;
  if (!state_readers_ready) {  // before any controller or free-run policy: nothing runs yet
    if (state_ != RunState::kHolding) set(RunState::kHolding, "waiting for state readers");
    return FrameAction::kIdle;
  }
  if (controller_present) ever_controlled_ = true;
  if (!controller_present && (!ever_controlled_ || p_.mode == SimModeKind::kLockstep)) {
    if (p_.no_controller == NoControllerPolicy::kFreeRun && !ever_controlled_) {
      if (state_ != RunState::kPaused) set(RunState::kRunning, "free run on the initial controls (no controller yet)");
      return FrameAction::kFreeRun;
    }
    set(RunState::kHolding, ever_controlled_ ? "controller lost: holding the current frame" : "waiting for a controller");
    return FrameAction::kIdle;
  }
  if (state_ != RunState::kPaused) set(RunState::kRunning, "controller present");
  return p_.mode == SimModeKind::kLockstep ? FrameAction::kLockstep : FrameAction::kRealtime;
}

bool FramePolicy::frame_ran() {
  ++frames_run_;
  if (step_budget_ > 0 && --step_budget_ == 0) set(RunState::kPaused, "step done");
  return p_.max_frames && frames_run_ >= p_.max_frames;
}

TimeoutPolicyKind FramePolicy::lockstep_timeout(std::uint64_t frame) {
  if (p_.timeout_policy == TimeoutPolicyKind::kStop) {
    stopped_by_timeout_ = true;
    set(RunState::kStopped, "stopped: command timeout at frame " + std::to_string(frame));
  }
  return p_.timeout_policy;
}

TimeoutPolicyKind FramePolicy::realtime_timeout(std::uint64_t frame) { return lockstep_timeout(frame); }

void FramePolicy::resume() {
  step_budget_ = 0;
  set(RunState::kRunning, "resumed");
}

bool FramePolicy::step(std::uint64_t frames) {
  if (state_ != RunState::kPaused) return false;
  step_budget_ = frames;
  return true;
}

std::vector<RunStateTransition> FramePolicy::take_transitions() {
  std::vector<RunStateTransition> t;
  t.swap(transitions_);
  return t;
}

void FramePolicy::set(RunState s, const std::string& why) {
  if (s == state_) return;
  transitions_.push_back({state_, s, why});
  state_ = s;
}

}  // namespace evtol
