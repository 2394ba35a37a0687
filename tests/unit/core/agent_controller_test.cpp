// core/agent_controller: one agent's on-board step -- preconditions,
// way-point flight and arrival, sensing range, first sight, determinism
// independent of the order states arrive in, and a head-on conflict.
#include "core/agent_controller.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace uavsim::core {
namespace {

AgentSpec Spec(const Eigen::Vector3d& p, const Eigen::Vector3d& v, std::vector<Eigen::Vector3d> w) {
  AgentSpec a;
  a.name = "A";
  a.position_enu_m = p;
  a.velocity_enu_mps = v;
  a.waypoints_enu_m = std::move(w);
  return a;
}

Observed Other(std::uint32_t id, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  AgentSpec s = Spec(p, v, {p + 100 * v});
  return {InitialState(s, id), 2.5};
}

TEST(AgentController, BrokenPreconditionsThrow) {
  const AgentSpec a = Spec({0, 0, 0}, {18, 0, 0}, {{300, 0, 0}});
  EXPECT_THROW(AgentController(0, a, AlgorithmConfig{}, 0.0, 2.0, 1), std::invalid_argument);
  EXPECT_THROW(AgentController(0, Spec({0, 0, 0}, {18, 0, 0}, {}), AlgorithmConfig{}, 0.25, 2.0, 1),
               std::invalid_argument);
  AgentController c(0, a, AlgorithmConfig{}, 0.25, 2.0, 1);
  AgentState own = InitialState(a, 0);
  AgentState wrong_id = own;
  wrong_id.id = 1;
  EXPECT_THROW(c.Step(wrong_id, {}), std::invalid_argument);
  AgentState arrived = own;
  arrived.status = AgentStatus::kArrived;
  EXPECT_THROW(c.Step(arrived, {}), std::invalid_argument);
  AgentState past_end = own;
  past_end.waypoint_index = 1;
  EXPECT_THROW(c.Step(past_end, {}), std::invalid_argument);
  EXPECT_THROW(c.Step(own, {{own, 2.5}}), std::invalid_argument);  // observes itself
}

TEST(AgentController, FliesTowardItsWaypointAndArrives) {
  // Straight at the way-point 20 m ahead: 18 m/s x 0.25 s = 4.5 m a step;
  // reached when the step's segment comes within radius + tolerance (4.5 m).
  const AgentSpec a = Spec({0, 0, 0}, {18, 0, 0}, {{20, 0, 0}, {20, 300, 0}});
  AgentController c(0, a, AlgorithmConfig{}, 0.25, 2.0, 1);
  AgentState s = InitialState(a, 0);
  StepOutput out = c.Step(s, {});
  EXPECT_FALSE(out.decision.avoiding);
  EXPECT_TRUE(out.decision.obstacles.empty());
  EXPECT_NEAR(out.next.position_enu_m.x(), 4.5, 1e-12);  // this step's velocity
  EXPECT_EQ(out.next.waypoint_index, 0u);
  s = out.next;
  for (int k = 0; k < 3; ++k) s = c.Step(s, {}).next;  // x = 18 after 4 steps: within 4.5 m of x = 20
  EXPECT_EQ(s.waypoint_index, 1u);
  EXPECT_EQ(s.status, AgentStatus::kActive);
  // The heading error now points to the second way-point, to the left.
  out = c.Step(s, {});
  EXPECT_GT(out.decision.heading_error_rad, 0.5);
  // The last way-point reached: arrived.
  const AgentSpec b = Spec({0, 0, 0}, {18, 0, 0}, {{6, 0, 0}});
  AgentController d(0, b, AlgorithmConfig{}, 0.25, 2.0, 1);
  const StepOutput last = d.Step(InitialState(b, 0), {});
  EXPECT_EQ(last.next.waypoint_index, 1u);
  EXPECT_EQ(last.next.status, AgentStatus::kArrived);
}

TEST(AgentController, SeesOnlyActiveAgentsWithinSensorRange) {
  const AgentSpec a = Spec({0, 0, 0}, {18, 0, 0}, {{300, 0, 0}});
  AgentController c(0, a, AlgorithmConfig{}, 0.25, 2.0, 1);  // range 250 m
  Observed far = Other(1, {251, 0, 0}, {-18, 0, 0});
  Observed near = Other(2, {0, 200, 0}, {0, -18, 0});
  Observed gone = Other(3, {0, 100, 0}, {0, -18, 0});
  gone.state.status = AgentStatus::kArrived;
  const StepOutput out = c.Step(InitialState(a, 0), {far, near, gone});
  ASSERT_EQ(out.decision.obstacles.size(), 1u);
  EXPECT_EQ(out.decision.obstacles[0].obstacle_id, 2u);
  EXPECT_FALSE(out.decision.obstacles[0].tracked);  // first sight: no velocity yet
  EXPECT_FALSE(out.decision.obstacles[0].conflict);
}

// Tracks are kept exactly for the obstacles seen this step (one merge pass
// over the id-ordered tracks and the step's id-ordered sightings): an
// obstacle out of range for a step is re-acquired from scratch, the others
// keep their velocity estimate, whatever the order the states arrive in.
TEST(AgentController, AnObstacleOutOfSightLosesOnlyItsOwnTrack) {
  const AgentSpec a = Spec({0, 0, 0}, {18, 0, 0}, {{300, 0, 0}});
  AgentController c(0, a, AlgorithmConfig{}, 0.25, 2.0, 1);  // range 250 m
  const AgentState own = InitialState(a, 0);
  const Observed o1 = Other(1, {0, 150, 0}, {0, -18, 0});
  const Observed o2_near = Other(2, {0, -150, 0}, {0, 18, 0});
  const Observed o2_far = Other(2, {0, -260, 0}, {0, 18, 0});
  const Observed o3 = Other(3, {150, 50, 0}, {-18, 0, 0});
  const auto tracked = [](const StepOutput& out, std::uint32_t id) {
    for (const ObstacleDecision& d : out.decision.obstacles) {
      if (d.obstacle_id == id) return d.tracked ? 1 : 0;
    }
    return -1;  // not seen
  };
  StepOutput out = c.Step(own, {o3, o1, o2_near});
  EXPECT_EQ(tracked(out, 1), 0);  // first sight of all three
  EXPECT_EQ(tracked(out, 2), 0);
  EXPECT_EQ(tracked(out, 3), 0);
  out = c.Step(own, {o2_near, o3, o1});
  EXPECT_EQ(tracked(out, 1), 1);
  EXPECT_EQ(tracked(out, 2), 1);
  EXPECT_EQ(tracked(out, 3), 1);
  out = c.Step(own, {o3, o2_far, o1});  // 2 out of range: its track is dropped
  EXPECT_EQ(tracked(out, 1), 1);
  EXPECT_EQ(tracked(out, 2), -1);
  EXPECT_EQ(tracked(out, 3), 1);
  out = c.Step(own, {o1, o2_near});  // 2 back (from scratch), 3 gone
  EXPECT_EQ(tracked(out, 1), 1);
  EXPECT_EQ(tracked(out, 2), 0);
  EXPECT_EQ(tracked(out, 3), -1);
  out = c.Step(own, {o3, o2_near, o1});  // 3 back from scratch, 2 tracked again
  EXPECT_EQ(tracked(out, 1), 1);
  EXPECT_EQ(tracked(out, 2), 1);
  EXPECT_EQ(tracked(out, 3), 0);
  out = c.Step(own, {});  // nothing seen: every track dropped
  EXPECT_TRUE(out.decision.obstacles.empty());
  out = c.Step(own, {o1});
  EXPECT_EQ(tracked(out, 1), 0);
}

TEST(AgentController, ResultDoesNotDependOnTheOrderStatesArriveIn) {
  const AgentSpec a = Spec({0, -200, 0}, {0, 18, 0}, {{0, 300, 0}});
  std::vector<Observed> others = {Other(4, {-150, 0, 0}, {18, 0, 0}), Other(1, {0, 150, 0}, {0, -18, 0}),
                                  Other(2, {150, 10, 0}, {-18, 0, 0})};
  std::vector<Observed> reversed(others.rbegin(), others.rend());
  AgentController c1(0, a, AlgorithmConfig{}, 0.25, 2.0, 77);
  AgentController c2(0, a, AlgorithmConfig{}, 0.25, 2.0, 77);
  AgentState s1 = InitialState(a, 0);
  AgentState s2 = s1;
  for (int k = 0; k < 20; ++k) {
    const StepOutput o1 = c1.Step(s1, others);
    const StepOutput o2 = c2.Step(s2, reversed);
    ASSERT_TRUE(o1.next == o2.next) << "step " << k;
    ASSERT_EQ(o1.decision.accel_cmd_radps2, o2.decision.accel_cmd_radps2);
    s1 = o1.next;
    s2 = o2.next;
  }
  // Another seed draws other sensor noise, so another trajectory.
  AgentController c3(0, a, AlgorithmConfig{}, 0.25, 2.0, 78);
  AgentState s3 = InitialState(a, 0);
  for (int k = 0; k < 20; ++k) s3 = c3.Step(s3, others).next;
  EXPECT_FALSE(s3 == s1);
}

TEST(AgentController, HeadOnConflictMakesItAvoidAndOffMakesItFlyOn) {
  // Two agents closing head-on at 36 m/s, 200 m apart.
  const AgentSpec a = Spec({0, -100, 0}, {0, 18, 0}, {{0, 400, 0}});
  Observed b = Other(1, {0, 100, 0}, {0, -18, 0});
  const auto first_avoiding_step = [&](const AlgorithmConfig& config) {
    AgentController c(0, a, config, 0.25, 2.0, 1);
    AgentState s = InitialState(a, 0);
    Observed other = b;
    for (int k = 0; k < 20; ++k) {
      const StepOutput out = c.Step(s, {other});
      if (out.decision.avoiding) {
        EXPECT_TRUE(out.decision.obstacles.at(0).conflict);
        EXPECT_TRUE(out.decision.obstacles.at(0).used);
        return k;
      }
      s = out.next;
      other.state.position_enu_m += other.state.velocity_enu_mps * 0.25;
    }
    return -1;
  };
  const int k = first_avoiding_step(AlgorithmConfig{});
  EXPECT_GE(k, 1);  // not on first sight: a velocity estimate is needed
  EXPECT_LE(k, 5);
  EXPECT_EQ(first_avoiding_step(*PresetConfig("off")), -1);
}

}  // namespace
}  // namespace uavsim::core
