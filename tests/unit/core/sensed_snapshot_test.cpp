// Hub delivery is exact: agents that sense from the world's snapshot (ids
// and positions of the active agents) step bit for bit as agents that read
// every full state. Checked on whole runs against RunInProcess (state hash,
// every decision) on rings and a sphere where agents come and go out of
// sensor range and arrive, plus the snapshot's own rules.
#include "core/sensed_snapshot.hpp"

#include <gtest/gtest.h>

#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"

namespace uavsim::core {
namespace {

Scenario Load(const std::string& name) {
  return loader::LoadScenarioFile(std::string(UAVSIM_SOURCE_DIR) + "/config/scenarios/" + name);
}

// RunInProcess's loop, but each agent senses from StatesFromSensed(SensedSnapshot(states at k)).
Outcome RunFromSnapshots(const Scenario& scenario, std::uint64_t seed, std::vector<std::vector<Decision>>* decisions) {
  Lockstep lockstep(scenario, seed, InitialStates(scenario, seed, false));
  std::vector<AgentController> controllers;
  for (std::uint32_t i = 0; i < scenario.agents.size(); ++i) {
    controllers.emplace_back(i, scenario.agents[i], scenario.algorithm, scenario.dt_s, scenario.waypoint_tolerance_m,
                             seed);
  }
  while (!lockstep.finished()) {
    const std::vector<SensedAgent> snapshot = SensedSnapshot(lockstep.states());
    std::vector<AgentState> next;
    std::vector<Decision> step_decisions(scenario.agents.size());
    for (std::uint32_t id : lockstep.Active()) {
      const AgentState& own = lockstep.states()[id];
      const std::vector<AgentState> view = StatesFromSensed(snapshot, scenario.agents.size(), own);
      StepOutput out = controllers[id].Step(own, ObservationsFor(scenario, view, id));
      next.push_back(out.next);
      step_decisions[id] = std::move(out.decision);
    }
    lockstep.Complete(next);
    decisions->push_back(std::move(step_decisions));
  }
  return lockstep.Finish();
}

bool SameDecision(const Decision& a, const Decision& b) {
  if (a.avoiding != b.avoiding || a.heading_error_rad != b.heading_error_rad ||
      a.elevation_error_rad != b.elevation_error_rad || a.accel_cmd_radps2 != b.accel_cmd_radps2 ||
      a.obstacles.size() != b.obstacles.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const ObstacleDecision& x = a.obstacles[i];
    const ObstacleDecision& y = b.obstacles[i];
    if (x.obstacle_id != y.obstacle_id || x.tracked != y.tracked || x.threat != y.threat || x.conflict != y.conflict ||
        x.head_on != y.head_on || x.used != y.used || !(x.tau_s == y.tau_s) || !(x.r_res_m == y.r_res_m)) {
      return false;
    }
  }
  return true;
}

class SnapshotRun : public ::testing::TestWithParam<const char*> {};

TEST_P(SnapshotRun, EqualsTheFullStateRunBitForBit) {
  const Scenario s = Load(GetParam());
  for (std::uint64_t seed : {1u, 2u}) {
    RunOptions o;
    o.keep_decisions = true;
    const RunResult ref = RunInProcess(s, seed, o);
    std::vector<std::vector<Decision>> got;
    const Outcome out = RunFromSnapshots(s, seed, &got);
    EXPECT_EQ(out.state_hash, ref.outcome.state_hash) << GetParam() << " seed " << seed;
    EXPECT_EQ(out.steps, ref.outcome.steps);
    ASSERT_EQ(got.size() + 1, ref.steps.size());
    std::size_t obstacles = 0;
    for (std::size_t k = 0; k < got.size(); ++k) {
      for (std::size_t i = 0; i < got[k].size(); ++i) {
        ASSERT_TRUE(SameDecision(got[k][i], ref.steps[k + 1].decisions[i])) << "step " << k << " agent " << i;
        obstacles += got[k][i].obstacles.size();
      }
    }
    EXPECT_GT(obstacles, 0u) << "the scenario must put agents in sensor range of each other";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, SnapshotRun,
                         ::testing::Values("s3_concentric.yaml", "ring_16.yaml", "sphere_8.yaml"));

AgentState At(std::uint32_t id, double x, AgentStatus status = AgentStatus::kActive) {
  AgentState s;
  s.id = id;
  s.position_enu_m = Eigen::Vector3d(x, 1.0 / 3.0, -x);
  s.velocity_enu_mps = Eigen::Vector3d(1, 2, 3);
  s.status = status;
  return s;
}

TEST(SensedSnapshot, ListsTheActiveAgentsInIdOrderWithTheirExactPositions) {
  const std::vector<AgentState> at_k{At(2, 0.1), At(0, 7.25), At(1, 3.0, AgentStatus::kArrived), At(3, 1e-300)};
  const std::vector<SensedAgent> s = SensedSnapshot(at_k);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].id, 0u);
  EXPECT_EQ(s[1].id, 2u);
  EXPECT_EQ(s[2].id, 3u);
  EXPECT_EQ(s[1].position_enu_m, at_k[0].position_enu_m);
  EXPECT_EQ(s[2].position_enu_m, at_k[3].position_enu_m);
}

TEST(SensedSnapshot, RebuildsAViewWithOwnStateAndUnlistedAgentsNotObserved) {
  const AgentState own = At(1, 5.0);
  const std::vector<AgentState> v = StatesFromSensed({{0, Eigen::Vector3d(1, 2, 3)}, {1, own.position_enu_m}}, 3, own);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_TRUE(v[0].IsActive());
  EXPECT_EQ(v[0].position_enu_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(v[1], own);
  EXPECT_EQ(v[2].status, AgentStatus::kLost);
  EXPECT_EQ(ObservationsFor(Scenario{}, {}, 0).size(), 0u);
}

TEST(SensedSnapshot, RejectsBadSnapshots) {
  const AgentState own = At(1, 5.0);
  EXPECT_THROW(StatesFromSensed({{3, Eigen::Vector3d::Zero()}}, 3, own), std::invalid_argument);
  EXPECT_THROW(StatesFromSensed({{0, Eigen::Vector3d::Zero()}, {0, Eigen::Vector3d::Zero()}}, 3, own),
               std::invalid_argument);
  EXPECT_THROW(StatesFromSensed({{1, Eigen::Vector3d(9, 9, 9)}}, 3, own), std::invalid_argument);
  EXPECT_THROW(StatesFromSensed({}, 1, own), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::core
