// The in-process reference simulator on the paper's scenarios (loaded from
// config/scenarios/), the degenerate zero-noise head-on, and determinism.
#include "core/simulator.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "loader/scenario_loader.hpp"

namespace uavsim::core {
namespace {

Scenario Load(const std::string& name) {
  return loader::LoadScenarioFile(std::string(UAVSIM_SOURCE_DIR) + "/config/scenarios/" + name);
}

struct PaperCase {
  const char* file;
  std::size_t agents;
};

// Readable names in test listings and ctest (gtest prints bytes otherwise).
void PrintTo(const PaperCase& c, std::ostream* os) { *os << c.file; }

std::string PaperCaseName(const ::testing::TestParamInfo<PaperCase>& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.find('.'));  // "s1_intersection"
  return name;
}

class PaperScenario : public ::testing::TestWithParam<PaperCase> {};

TEST_P(PaperScenario, FliesClearAndReachesEveryWaypoint) {
  const Scenario s = Load(GetParam().file);
  ASSERT_EQ(s.agents.size(), GetParam().agents);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    RunOptions o;
    o.keep_states = false;
    const RunResult r = RunInProcess(s, seed, o);
    EXPECT_EQ(r.outcome.collisions, 0u) << GetParam().file << " seed " << seed;
    EXPECT_EQ(r.outcome.waypoints_reached, r.outcome.waypoints_total) << GetParam().file << " seed " << seed;
    EXPECT_EQ(r.outcome.end_reason, EndReason::kAllArrived);
    for (const PairSeparation& p : r.outcome.pairs) EXPECT_GT(p.min_clearance_m, 0.0);
  }
}

TEST_P(PaperScenario, AvoidanceOffCollidesOrComesCloserThanAvoidanceOn) {
  Scenario on = Load(GetParam().file);
  Scenario off = on;
  off.algorithm = *PresetConfig("off");
  RunOptions o;
  o.keep_states = false;
  const Outcome a = RunInProcess(on, 1, o).outcome;
  const Outcome b = RunInProcess(off, 1, o).outcome;
  double min_on = 1e9, min_off = 1e9;
  for (const auto& p : a.pairs) min_on = std::min(min_on, p.min_clearance_m);
  for (const auto& p : b.pairs) min_off = std::min(min_off, p.min_clearance_m);
  EXPECT_LT(min_off, 0.0) << "the paper's scenarios are collision courses";
  EXPECT_GT(min_on, min_off + 5.0);
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScenario,
                         ::testing::Values(PaperCase{"s1_intersection.yaml", 2}, PaperCase{"s2_head_on.yaml", 2},
                                           PaperCase{"s3_concentric.yaml", 3}),
                         PaperCaseName);

TEST(Simulator, ZeroNoiseExactHeadOnSeparates) {
  Scenario s = Load("s2_head_on.yaml");
  for (AlgorithmConfig* c : {&s.algorithm}) {
    c->sensor.camera_sigma_rad = 0;
    c->sensor.range_sigma_m = 0;
    c->sensor.airspeed_sigma_mps = 0;
    c->sensor.position_sigma_m = 0;
  }
  RunOptions o;
  const RunResult r = RunInProcess(s, 1, o);
  EXPECT_EQ(r.outcome.collisions, 0u);
  EXPECT_EQ(r.outcome.waypoints_reached, 2u);
  EXPECT_GT(r.outcome.pairs[0].min_clearance_m, 0.0);
  // Exact symmetry: the two agents stay mirror images through the origin.
  for (const StepRecord& rec : r.steps) {
    if (!rec.states[0].IsActive() || !rec.states[1].IsActive()) break;
    EXPECT_NEAR((rec.states[0].position_enu_m + rec.states[1].position_enu_m).norm(), 0.0, 1e-6) << "step " << rec.step;
  }
}

TEST(Simulator, SameSeedSameStatesDifferentSeedDifferentHash) {
  const Scenario s = Load("s3_concentric.yaml");
  const RunResult a = RunInProcess(s, 5);
  const RunResult b = RunInProcess(s, 5);
  const RunResult c = RunInProcess(s, 6);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t k = 0; k < a.steps.size(); ++k) ASSERT_EQ(a.steps[k].states, b.steps[k].states);
  EXPECT_EQ(a.outcome.state_hash, b.outcome.state_hash);
  EXPECT_NE(a.outcome.state_hash, c.outcome.state_hash);
}

TEST(Simulator, LockstepRejectsMissingOrForeignStates) {
  const Scenario s = Load("s2_head_on.yaml");
  Lockstep l(s, 1, InitialStates(s, 1, false));
  EXPECT_THROW(l.Complete({l.states()[0]}), std::invalid_argument);  // agent 1 missing
  EXPECT_THROW(l.Complete({l.states()[0], l.states()[0]}), std::invalid_argument);
  EXPECT_NO_THROW(l.Complete({l.states()[0], l.states()[1]}));
  EXPECT_EQ(l.step(), 1u);
}

TEST(Simulator, PerturbationIsReproducibleFromTheSeed) {
  const Scenario s = Load("s1_intersection.yaml");
  const auto a = InitialStates(s, 9, true);
  const auto b = InitialStates(s, 9, true);
  const auto c = InitialStates(s, 10, true);
  EXPECT_EQ(a, b);
  EXPECT_NE(a[0].position_enu_m, c[0].position_enu_m);
  EXPECT_NEAR(a[0].velocity_enu_mps.norm(), s.agents[0].speed_mps, 1e-9);
  EXPECT_LT((a[0].position_enu_m - s.agents[0].position_enu_m).norm(), 10.0);
}

}  // namespace
}  // namespace uavsim::core
