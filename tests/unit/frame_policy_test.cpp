// The sim node's frame policy (sim_core/node/frame_policy.h) on its own: no DDS, no clocks.
#include "sim_core/node/frame_policy.h"

#include <gtest/gtest.h>

namespace evtol {
namespace {

FramePolicyParams params(SimModeKind mode = SimModeKind::kLockstep,
                         NoControllerPolicy no_controller = NoControllerPolicy::kHold,
                         TimeoutPolicyKind timeout = TimeoutPolicyKind::kHoldLast, std::uint64_t max_frames = 0) {
  return FramePolicyParams{mode, no_controller, timeout, max_frames};
}

TEST(FramePolicy, HoldsTheInitialConditionUntilAControllerAppears) {
  FramePolicy p(params());
  EXPECT_EQ(p.next(true, false), FrameAction::kIdle);
  EXPECT_EQ(p.state(), RunState::kHolding);
  EXPECT_TRUE(p.take_transitions().empty());  // it starts holding: no change to report
  EXPECT_EQ(p.next(true, true), FrameAction::kLockstep);
  const auto t = p.take_transitions();
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].from, RunState::kHolding);
  EXPECT_EQ(t[0].to, RunState::kRunning);
  EXPECT_EQ(t[0].why, "controller present");
}

TEST(FramePolicy, FreeRunsOnlyBeforeTheFirstController) {
  FramePolicy p(params(SimModeKind::kLockstep, NoControllerPolicy::kFreeRun));
  EXPECT_EQ(p.next(true, false), FrameAction::kFreeRun);
  EXPECT_EQ(p.state(), RunState::kRunning);
  EXPECT_EQ(p.next(true, true), FrameAction::kLockstep);
  // Once a controller has flown it, losing it holds the frame (lockstep) instead.
  EXPECT_EQ(p.next(true, false), FrameAction::kIdle);
  EXPECT_EQ(p.state(), RunState::kHolding);
  EXPECT_EQ(p.take_transitions().back().why, "controller lost: holding the current frame");
}

TEST(FramePolicy, RealtimeGoesOnWhenTheControllerIsLost) {
  FramePolicy p(params(SimModeKind::kRealtime));
  EXPECT_EQ(p.next(true, false), FrameAction::kIdle);  // none yet: hold
  EXPECT_EQ(p.next(true, true), FrameAction::kRealtime);
  EXPECT_EQ(p.next(true, false), FrameAction::kRealtime);  // the timeout policy acts, frames go on
  EXPECT_EQ(p.state(), RunState::kRunning);
}

TEST(FramePolicy, WaitsForTheStateReadersBeforeAnything) {
  FramePolicy p(params(SimModeKind::kLockstep, NoControllerPolicy::kFreeRun));
  EXPECT_EQ(p.next(false, true), FrameAction::kIdle);
  EXPECT_FALSE(p.ever_controlled());  // a controller seen while waiting does not count yet
  EXPECT_EQ(p.next(true, true), FrameAction::kLockstep);
  EXPECT_EQ(p.next(false, true), FrameAction::kIdle);
  EXPECT_EQ(p.take_transitions().back().why, "waiting for state readers");
}

TEST(FramePolicy, PauseHoldsAndStepRunsExactlyTheBudget) {
  FramePolicy p(params());
  ASSERT_EQ(p.next(true, true), FrameAction::kLockstep);
  EXPECT_FALSE(p.frame_ran());
  EXPECT_FALSE(p.step(3));  // STEP is refused unless paused
  p.pause();
  EXPECT_EQ(p.next(true, true), FrameAction::kIdle);
  EXPECT_EQ(p.state(), RunState::kPaused);
  ASSERT_TRUE(p.step(2));
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(p.next(true, true), FrameAction::kLockstep);
    EXPECT_EQ(p.state(), RunState::kPaused);  // stepping does not leave the paused state
    p.frame_ran();
  }
  EXPECT_EQ(p.next(true, true), FrameAction::kIdle);
  EXPECT_EQ(p.frames_run(), 3u);
  const auto t = p.take_transitions();
  EXPECT_EQ(t.back().why, "paused") << "a spent budget while paused changes nothing";
  p.resume();
  EXPECT_EQ(p.next(true, true), FrameAction::kLockstep);
  EXPECT_EQ(p.state(), RunState::kRunning);
}

TEST(FramePolicy, AStepBudgetSpentWhileRunningPauses) {
  FramePolicy p(params());
  p.pause();
  ASSERT_TRUE(p.step(1));
  p.resume();  // resume clears the budget
  EXPECT_EQ(p.step_budget(), 0u);
  p.pause();
  ASSERT_TRUE(p.step(1));
  p.next(true, true);
  p.frame_ran();
  EXPECT_EQ(p.state(), RunState::kPaused);
}

TEST(FramePolicy, StopsAtTheFrameLimit) {
  FramePolicy p(params(SimModeKind::kLockstep, NoControllerPolicy::kHold, TimeoutPolicyKind::kHoldLast, 2));
  p.next(true, true);
  EXPECT_FALSE(p.frame_ran());
  p.next(true, true);
  EXPECT_TRUE(p.frame_ran());
}

TEST(FramePolicy, LockstepTimeoutFollowsThePolicy) {
  for (TimeoutPolicyKind k : {TimeoutPolicyKind::kHoldLast, TimeoutPolicyKind::kHoldTrim}) {
    FramePolicy p(params(SimModeKind::kLockstep, NoControllerPolicy::kHold, k));
    p.next(true, true);
    EXPECT_EQ(p.lockstep_timeout(7), k);
    EXPECT_EQ(p.state(), RunState::kRunning);
    EXPECT_FALSE(p.exit_on_timeout());
  }
  FramePolicy p(params(SimModeKind::kLockstep, NoControllerPolicy::kHold, TimeoutPolicyKind::kStop));
  p.next(true, true);
  p.take_transitions();
  EXPECT_EQ(p.lockstep_timeout(7), TimeoutPolicyKind::kStop);
  EXPECT_EQ(p.state(), RunState::kStopped);
  EXPECT_TRUE(p.exit_on_timeout());
  EXPECT_EQ(p.take_transitions().at(0).why, "stopped: command timeout at frame 7");
}

TEST(FramePolicy, ModeChangesTakeEffectOnTheNextFrame) {
  FramePolicy p(params());
  EXPECT_EQ(p.next(true, true), FrameAction::kLockstep);
  p.set_mode(SimModeKind::kRealtime);
  EXPECT_EQ(p.next(true, true), FrameAction::kRealtime);
}

TEST(FramePolicy, ReportsEachChangeOnceAndInOrder) {
  FramePolicy p(params());
  p.next(true, true);
  p.pause();
  p.pause();  // no change: nothing recorded
  p.stop("stop requested");
  const auto t = p.take_transitions();
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].to, RunState::kRunning);
  EXPECT_EQ(t[1].to, RunState::kPaused);
  EXPECT_EQ(t[2].to, RunState::kStopped);
  EXPECT_EQ(t[2].why, "stop requested");
  EXPECT_TRUE(p.take_transitions().empty());
}

}  // namespace
}  // namespace evtol
