// The lockstep answer rule (idl/lockstep_responder.h): the same key gets the same answer
// with no new cycle, a lower key restarts the controller first, a higher key is a new cycle.
#include "idl/lockstep_responder.h"

#include <gtest/gtest.h>

#include <vector>

namespace evtol::lockstep {
namespace {

struct Controller {
  int cycles = 0;
  std::vector<std::uint64_t> restarts;  // the last key answered before each restart
  Responder<int> responder;
  int take(std::uint64_t key) {
    return responder.respond(
        key, [&](std::uint64_t last) { restarts.push_back(last); cycles = 0; }, [&] { return ++cycles; });
  }
};

TEST(LockstepResponder, TheFirstSampleIsACycle) {
  Controller c;
  EXPECT_FALSE(c.responder.has_answer());
  EXPECT_EQ(c.take(5), 1);
  EXPECT_TRUE(c.responder.has_answer());
  EXPECT_EQ(c.responder.last_key(), 5u);
}

TEST(LockstepResponder, ARepublishedSampleGetsTheSameAnswerWithoutACycle) {
  Controller c;
  EXPECT_EQ(c.take(0), 1);
  EXPECT_EQ(c.take(0), 1);
  EXPECT_EQ(c.take(0), 1);
  EXPECT_EQ(c.cycles, 1);
  EXPECT_EQ(c.take(1), 2);
  EXPECT_EQ(c.take(1), 2);
  EXPECT_TRUE(c.restarts.empty());
}

TEST(LockstepResponder, AHigherKeyIsANewCycleEvenWithAGap) {
  Controller c;
  c.take(10);
  EXPECT_EQ(c.take(13), 2);  // frames 11, 12 missed: answered as they come
  EXPECT_TRUE(c.restarts.empty());
}

TEST(LockstepResponder, ALowerKeyRestartsTheControllerThenAnswersIt) {
  Controller c;
  c.take(0);
  c.take(1);
  c.take(2);
  EXPECT_EQ(c.take(0), 1);  // a sim reset: the restarted controller's first cycle
  ASSERT_EQ(c.restarts.size(), 1u);
  EXPECT_EQ(c.restarts[0], 2u);
  EXPECT_EQ(c.responder.last_key(), 0u);
  EXPECT_EQ(c.take(0), 1);  // and then the usual repeat
  EXPECT_EQ(c.restarts.size(), 1u);
}

TEST(LockstepResponder, ForgetMakesTheNextSampleTheFirst) {
  Controller c;
  c.take(7);
  c.responder.forget();
  EXPECT_EQ(c.take(7), 2);  // answered anew, not repeated
  c.responder.forget();
  EXPECT_EQ(c.take(3), 3);  // nothing to compare with: no restart
  EXPECT_TRUE(c.restarts.empty());
}

}  // namespace
}  // namespace evtol::lockstep
