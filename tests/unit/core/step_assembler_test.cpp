// core/step_assembler: the steps of a run observed from outside (the
// monitor) from state samples that arrive late, out of order or not at all:
// complete steps in order, agents carried or lost, and gaps when the caller
// gives up.
#include "core/step_assembler.hpp"

#include <gtest/gtest.h>

#include "tests/unit/core/two_agents.hpp"

namespace uavsim::core {
namespace {

Scenario TwoAgents() { return testing::TwoAgents({Eigen::Vector3d(1000, 0, 0)}); }

AgentState At(std::uint32_t id, double x, AgentStatus status = AgentStatus::kActive) {
  AgentState s;
  s.id = id;
  s.position_enu_m = Eigen::Vector3d(x, 0, 0);
  s.status = status;
  return s;
}

StepAssembler::Sample Sample(std::uint32_t id, double x, AgentStatus status = AgentStatus::kActive) {
  StepAssembler::Sample s;
  s.state = At(id, x, status);
  s.compute_time_s = 1e-6 * (id + 1);
  s.decision.avoiding = id == 1;
  return s;
}

struct Sink {
  std::vector<StepAssembler::Step> steps;
  std::vector<std::pair<StepAssembler::Gap, bool>> gaps;
  bool Poll(StepAssembler& a, bool give_up = false) {
    return a.Poll(
        give_up, [&](const StepAssembler::Step& s) { steps.push_back(s); },
        [&](const StepAssembler::Gap& g, bool trailing) { gaps.emplace_back(g, trailing); });
  }
  std::vector<std::uint64_t> StepNumbers() const {
    std::vector<std::uint64_t> out;
    for (const auto& s : steps) out.push_back(s.record.step);
    return out;
  }
};

StepAssembler Fresh() { return StepAssembler(TwoAgents(), {At(0, 0.0), At(1, 10.0)}); }

TEST(StepAssembler, StepZeroIsTheInitialStatesThenCompleteStepsInOrder) {
  StepAssembler a = Fresh();
  Sink sink;
  // Step 2 complete before step 1: nothing after step 0 until step 1 is.
  EXPECT_TRUE(a.AddState(2, Sample(0, 2.0)));
  EXPECT_TRUE(a.AddState(2, Sample(1, 12.0)));
  EXPECT_TRUE(a.AddState(1, Sample(0, 1.0)));
  EXPECT_FALSE(sink.Poll(a));
  EXPECT_EQ(sink.StepNumbers(), (std::vector<std::uint64_t>{0}));
  EXPECT_TRUE(sink.steps[0].record.decisions.empty()) << "step 0 has no decisions";
  EXPECT_EQ(sink.steps[0].record.compute_us, (std::vector<double>{0.0, 0.0}));
  ASSERT_EQ(sink.steps[0].separations.size(), 1u);
  EXPECT_DOUBLE_EQ(sink.steps[0].separations[0].min_distance_m, 10.0);
  a.AddState(1, Sample(1, 11.0));
  EXPECT_FALSE(sink.Poll(a)) << "the end is not known";
  EXPECT_EQ(sink.StepNumbers(), (std::vector<std::uint64_t>{0, 1, 2}));
  const auto& s1 = sink.steps[1];
  EXPECT_DOUBLE_EQ(s1.time_s, 0.25);
  EXPECT_EQ(s1.record.states[1].position_enu_m.x(), 11.0);
  EXPECT_DOUBLE_EQ(s1.record.compute_us[1], 2.0);
  EXPECT_TRUE(s1.record.decisions[1].avoiding);
  EXPECT_DOUBLE_EQ(sink.steps[2].separations[0].min_distance_m, 10.0);
  EXPECT_EQ(a.next_step(), 3u);
  EXPECT_FALSE(a.AddState(2, Sample(0, 2.0))) << "a step already emitted";
  a.SetEnd(2);
  EXPECT_TRUE(sink.Poll(a));
  EXPECT_TRUE(sink.gaps.empty());
}

TEST(StepAssembler, InactiveAgentsAreCarriedAndTheLostAreMarked) {
  StepAssembler a = Fresh();
  Sink sink;
  a.AddState(1, Sample(0, 1.0, AgentStatus::kArrived));
  a.AddState(1, Sample(1, 11.0));
  sink.Poll(a);
  ASSERT_EQ(sink.steps.size(), 2u);
  EXPECT_TRUE(sink.steps[1].separations.empty()) << "agent 0 arrived: no active pair";
  // Step 2 needs only agent 1 (agent 0 arrived at 1 and is carried).
  a.AddState(2, Sample(1, 12.0));
  sink.Poll(a);
  ASSERT_EQ(sink.steps.size(), 3u);
  EXPECT_EQ(sink.steps[2].record.states[0].position_enu_m.x(), 1.0);
  EXPECT_EQ(sink.steps[2].record.states[0].status, AgentStatus::kArrived);
  EXPECT_DOUBLE_EQ(sink.steps[2].record.compute_us[0], 0.0) << "a carried agent did not step";
  // Agent 1 declared lost at step 2: step 3 carries it with status lost, no sample needed.
  a.AddLost(1, 2);
  sink.Poll(a);
  ASSERT_EQ(sink.steps.size(), 4u);
  EXPECT_EQ(sink.steps[3].record.states[1].status, AgentStatus::kLost);
  EXPECT_EQ(sink.steps[3].record.states[1].position_enu_m.x(), 12.0);
  // Nobody is active any more: nothing further is emitted.
  sink.Poll(a);
  EXPECT_EQ(sink.steps.size(), 4u);
}

TEST(StepAssembler, ALostEventAtTheStepItselfStillNeedsTheSample) {
  StepAssembler a = Fresh();
  Sink sink;
  a.AddLost(1, 1);  // lost at 1: its state 1 is still due (it stepped 0 -> 1)
  a.AddState(1, Sample(0, 1.0));
  sink.Poll(a);
  EXPECT_EQ(sink.StepNumbers(), (std::vector<std::uint64_t>{0}));
  a.AddState(1, Sample(1, 11.0));
  a.AddState(2, Sample(0, 2.0));
  sink.Poll(a);
  ASSERT_EQ(sink.StepNumbers(), (std::vector<std::uint64_t>{0, 1, 2}));
  EXPECT_EQ(sink.steps[2].record.states[1].status, AgentStatus::kLost);
}

TEST(StepAssembler, NothingIsGivenUpWithoutTheCaller) {
  StepAssembler a = Fresh();
  Sink sink;
  a.AddState(1, Sample(0, 1.0));  // agent 1's state 1 never comes
  for (std::uint64_t k = 2; k <= 5; ++k) {
    a.AddState(k, Sample(0, k));
    a.AddState(k, Sample(1, 10.0 + k));
  }
  a.SetEnd(6);
  EXPECT_FALSE(sink.Poll(a));
  EXPECT_EQ(sink.StepNumbers(), (std::vector<std::uint64_t>{0}));
  EXPECT_TRUE(sink.gaps.empty());
  // Giving up: steps 2..5 assembled on step 0, the hole 1 and the missing 6 are gaps.
  EXPECT_TRUE(sink.Poll(a, true));
  EXPECT_EQ(sink.StepNumbers(), (std::vector<std::uint64_t>{0, 2, 3, 4, 5}));
  ASSERT_EQ(sink.gaps.size(), 2u);
  EXPECT_EQ(sink.gaps[0].first, StepAssembler::Gap(1, 1));
  EXPECT_FALSE(sink.gaps[0].second) << "step 2 follows the hole";
  EXPECT_EQ(sink.gaps[1].first, StepAssembler::Gap(6, 6));
  EXPECT_TRUE(sink.gaps[1].second) << "nothing follows: the steps up to the end never came";
  EXPECT_EQ(a.gaps(), (std::vector<StepAssembler::Gap>{{1, 1}, {6, 6}}));
  EXPECT_TRUE(a.done());
  EXPECT_FALSE(a.AddState(6, Sample(0, 6.0))) << "given up";
}

TEST(StepAssembler, GivingUpBeforeTheEndIsKnownDoesNothing) {
  StepAssembler a = Fresh();
  Sink sink;
  a.AddState(2, Sample(0, 2.0));
  a.AddState(2, Sample(1, 12.0));
  EXPECT_FALSE(sink.Poll(a, true));
  EXPECT_EQ(sink.StepNumbers(), (std::vector<std::uint64_t>{0}));
  EXPECT_TRUE(sink.gaps.empty());
}

TEST(StepAssembler, GivingUpWithNothingAfterTheHoleIsOneTrailingGap) {
  StepAssembler a = Fresh();
  Sink sink;
  a.SetEnd(4);
  EXPECT_TRUE(sink.Poll(a, true));
  ASSERT_EQ(sink.gaps.size(), 1u);
  EXPECT_EQ(sink.gaps[0].first, StepAssembler::Gap(1, 4));
  EXPECT_TRUE(sink.gaps[0].second);
}

TEST(StepAssembler, AContinuedRunStartsAfterItsLastRecordedStep) {
  StepAssembler a(TwoAgents(), 7, {At(0, 7.0), At(1, 17.0)});
  Sink sink;
  EXPECT_FALSE(a.AddState(7, Sample(0, 7.0))) << "recorded by the predecessor";
  EXPECT_TRUE(a.AddState(8, Sample(0, 8.0)));
  a.AddState(8, Sample(1, 18.0));
  a.SetEnd(8);
  EXPECT_TRUE(sink.Poll(a));
  EXPECT_EQ(sink.StepNumbers(), (std::vector<std::uint64_t>{8})) << "step 0 is not emitted again";
  EXPECT_EQ(a.current()[1].position_enu_m.x(), 18.0);
}

}  // namespace
}  // namespace uavsim::core
