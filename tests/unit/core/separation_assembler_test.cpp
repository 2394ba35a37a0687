// Separations of a run observed from outside (the monitor): ticks and states
// arrive separately, late or not at all; a missing sample becomes a gap after
// a deadline instead of holding back every later step.
#include "core/separation_assembler.hpp"

#include <gtest/gtest.h>

namespace uavsim::core {
namespace {

Scenario TwoAgents() {
  Scenario s;
  s.name = "t";
  s.dt_s = 0.25;
  for (int i = 0; i < 2; ++i) {
    AgentSpec a;
    a.name = i ? "B" : "A";
    a.waypoints_enu_m = {Eigen::Vector3d(1000, 0, 0)};
    s.agents.push_back(a);
  }
  return s;
}

AgentState At(std::uint32_t id, double x) {
  AgentState s;
  s.id = id;
  s.position_enu_m = Eigen::Vector3d(x, 0, 0);
  return s;
}

struct Sink {
  std::vector<SeparationAssembler::Step> steps;
  void operator()(const SeparationAssembler::Step& s) { steps.push_back(s); }
};

void Feed(SeparationAssembler& a, std::uint64_t k, bool state_b = true) {
  a.AddTick(k, {0, 1});
  a.AddState(k, At(0, 0.0));
  if (state_b) a.AddState(k, At(1, 10.0 + static_cast<double>(k)));
}

TEST(SeparationAssembler, EmitsCompleteStepsInOrder) {
  SeparationAssembler a(1.0);
  a.SetScenario(TwoAgents());
  Sink sink;
  // Step 1 complete before step 0's states: nothing until step 0 is.
  a.AddTick(0, {0, 1});
  Feed(a, 1);
  EXPECT_FALSE(a.Poll(0.0, false, std::ref(sink)));
  EXPECT_TRUE(sink.steps.empty());
  a.AddState(0, At(0, 0.0));
  a.AddState(0, At(1, 10.0));
  EXPECT_TRUE(a.Poll(0.0, false, std::ref(sink)));
  ASSERT_EQ(sink.steps.size(), 2u);
  EXPECT_EQ(sink.steps[0].step, 0u);
  EXPECT_EQ(sink.steps[1].step, 1u);
  EXPECT_DOUBLE_EQ(sink.steps[1].time_s, 0.25);
  ASSERT_EQ(sink.steps[1].pairs.size(), 1u);
  EXPECT_DOUBLE_EQ(sink.steps[1].pairs[0].min_distance_m, 11.0);
  EXPECT_TRUE(a.gaps().empty());
  EXPECT_EQ(a.next_step(), 2u);
}

TEST(SeparationAssembler, AStepWithNobodyActiveHasNoPairs) {
  SeparationAssembler a(1.0);
  a.SetScenario(TwoAgents());
  Sink sink;
  a.AddTick(0, {});
  EXPECT_TRUE(a.Poll(0.0, false, std::ref(sink)));
  ASSERT_EQ(sink.steps.size(), 1u);
  EXPECT_TRUE(sink.steps[0].pairs.empty());
}

TEST(SeparationAssembler, KeepsTicksAndStatesUntilTheScenarioIsKnown) {
  SeparationAssembler a(1.0);
  Sink sink;
  Feed(a, 0);
  EXPECT_FALSE(a.Poll(0.0, false, std::ref(sink)));
  a.SetScenario(TwoAgents());
  EXPECT_TRUE(a.Poll(0.0, false, std::ref(sink)));
  EXPECT_EQ(sink.steps.size(), 1u);
}

TEST(SeparationAssembler, AMissingSampleBecomesAGapAfterTheDeadline) {
  SeparationAssembler a(1.0);
  a.SetScenario(TwoAgents());
  Sink sink;
  Feed(a, 0);
  Feed(a, 1, /*state_b=*/false);  // agent 1's state 1 never comes
  Feed(a, 2);
  Feed(a, 3);
  a.Poll(10.0, false, std::ref(sink));
  ASSERT_EQ(sink.steps.size(), 1u);  // step 0; step 1 blocked since 10.0
  a.Poll(10.9, false, std::ref(sink));
  EXPECT_EQ(sink.steps.size(), 1u);  // not yet overdue
  EXPECT_TRUE(a.Poll(11.0, false, std::ref(sink)));
  ASSERT_EQ(sink.steps.size(), 3u);
  EXPECT_EQ(sink.steps[1].step, 2u);
  EXPECT_EQ(sink.steps[2].step, 3u);
  ASSERT_EQ(a.gaps().size(), 1u);
  EXPECT_EQ(a.gaps()[0], SeparationAssembler::Gap(1, 1));
  // The late sample is now stale and ignored.
  a.AddState(1, At(1, 5.0));
  EXPECT_TRUE(a.Poll(12.0, false, std::ref(sink)));
  EXPECT_EQ(sink.steps.size(), 3u);
}

TEST(SeparationAssembler, TheLastStepWaitsForTheEndThenGivesUp) {
  SeparationAssembler a(0.5);
  a.SetScenario(TwoAgents());
  Sink sink;
  Feed(a, 0, false);
  // No later step and the run not over: wait, however long.
  EXPECT_FALSE(a.Poll(0.0, false, std::ref(sink)));
  EXPECT_FALSE(a.Poll(99.0, false, std::ref(sink)));
  a.SetEnded(0);  // the deadline runs from here
  EXPECT_FALSE(a.Poll(100.0, false, std::ref(sink)));
  EXPECT_FALSE(a.Poll(100.4, false, std::ref(sink)));
  EXPECT_TRUE(a.Poll(100.5, false, std::ref(sink)));
  EXPECT_TRUE(sink.steps.empty());
  ASSERT_EQ(a.gaps().size(), 1u);
  EXPECT_EQ(a.gaps()[0], SeparationAssembler::Gap(0, 0));
}

TEST(SeparationAssembler, StepsWithoutATickAreAGapAndGapsMerge) {
  SeparationAssembler a(1.0);
  a.SetScenario(TwoAgents());
  Sink sink;
  // Ticks 0..2 never came (reader matched late); step 3 is the first seen.
  a.AddState(1, At(0, 0.0));
  Feed(a, 3, false);
  Feed(a, 4);
  EXPECT_TRUE(a.Poll(0.0, /*give_up=*/true, std::ref(sink)));
  ASSERT_EQ(sink.steps.size(), 1u);
  EXPECT_EQ(sink.steps[0].step, 4u);
  ASSERT_EQ(a.gaps().size(), 1u);
  EXPECT_EQ(a.gaps()[0], SeparationAssembler::Gap(0, 3));
}

TEST(SeparationAssembler, TheRunIsNotDoneBeforeItsLastStepsTicksCame) {
  SeparationAssembler a(1.0);
  a.SetScenario(TwoAgents());
  Sink sink;
  Feed(a, 0);
  Feed(a, 1);
  a.SetEnded(3);  // the outcome says step 3 is the last; ticks 2 and 3 are still on their way
  EXPECT_FALSE(a.Poll(0.0, false, std::ref(sink)));
  EXPECT_EQ(sink.steps.size(), 2u);
  Feed(a, 2);
  EXPECT_FALSE(a.Poll(0.0, false, std::ref(sink)));
  Feed(a, 3);
  EXPECT_TRUE(a.Poll(0.0, false, std::ref(sink)));
  EXPECT_EQ(sink.steps.size(), 4u);
  EXPECT_TRUE(a.gaps().empty());
}

TEST(SeparationAssembler, GivingUpAtTheEndCoversTheStepsWithoutTicks) {
  SeparationAssembler a(1.0);
  a.SetScenario(TwoAgents());
  Sink sink;
  Feed(a, 0);
  a.SetEnded(4);
  EXPECT_TRUE(a.Poll(0.0, true, std::ref(sink)));
  EXPECT_EQ(sink.steps.size(), 1u);
  ASSERT_EQ(a.gaps().size(), 1u);
  EXPECT_EQ(a.gaps()[0], SeparationAssembler::Gap(1, 4));
  EXPECT_EQ(a.next_step(), 5u);
}

TEST(SeparationAssembler, GiveUpWithoutAScenarioLeavesOnlyGaps) {
  SeparationAssembler a(1.0);
  Sink sink;
  Feed(a, 0);
  Feed(a, 1);
  EXPECT_TRUE(a.Poll(0.0, true, std::ref(sink)));
  EXPECT_TRUE(sink.steps.empty());
  ASSERT_EQ(a.gaps().size(), 1u);
  EXPECT_EQ(a.gaps()[0], SeparationAssembler::Gap(0, 1));
}

}  // namespace
}  // namespace uavsim::core
