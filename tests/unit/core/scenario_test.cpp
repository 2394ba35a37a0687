// core/scenario: step count, the rules of ValidateScenario (key paths and
// messages), the initial state and the seeded perturbation.
#include "core/scenario.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace uavsim::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

AgentSpec Agent(const std::string& name, const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  AgentSpec a;
  a.name = name;
  a.position_enu_m = p;
  a.velocity_enu_mps = v;
  a.waypoints_enu_m = {w};
  return a;
}

Scenario Valid() {
  Scenario s;
  s.name = "t";
  s.agents = {Agent("A1", {0, -250, 0}, {0, 18, 0}, {0, 250, 0}), Agent("A2", {-250, 0, 0}, {18, 0, 0}, {250, 0, 0})};
  return s;
}

// The key paths of the issues, in order.
std::vector<std::string> Keys(const Scenario& s) {
  std::vector<std::string> keys;
  for (const ScenarioIssue& i : ValidateScenario(s)) keys.push_back(i.key_path);
  return keys;
}

TEST(Scenario, StepCountRoundsUpButNotForRoundingNoise) {
  Scenario s;
  s.dt_s = 0.25;
  s.duration_s = 120.0;
  EXPECT_EQ(s.StepCount(), 480u);
  s.duration_s = 120.1;
  EXPECT_EQ(s.StepCount(), 481u);
  s.dt_s = 0.1;
  s.duration_s = 0.3;  // 0.3 / 0.1 = 2.9999999999999996
  EXPECT_EQ(s.StepCount(), 3u);
}

TEST(ValidateScenario, AValidScenarioHasNoIssues) { EXPECT_TRUE(ValidateScenario(Valid()).empty()); }

TEST(ValidateScenario, EachRuleNamesItsKey) {
  using V = std::vector<std::string>;
  Scenario s = Valid();
  s.name.clear();
  EXPECT_EQ(Keys(s), V{"name"});
  s = Valid();
  s.dt_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Keys(s), V{"dt_s"});
  s = Valid();
  s.duration_s = 1e8;  // 4e8 steps of 0.25 s
  ASSERT_EQ(Keys(s), V{"duration_s"});
  EXPECT_EQ(ValidateScenario(s)[0].message.rfind("more than 1e8 steps", 0), 0u);
  s = Valid();
  s.waypoint_tolerance_m = -1;
  EXPECT_EQ(Keys(s), V{"waypoint_tolerance_m"});
  s = Valid();
  s.agents[1].name = "A1";
  ASSERT_EQ(Keys(s), V{"agents[1].name"});
  EXPECT_EQ(ValidateScenario(s)[0].message, "duplicate agent name 'A1'");
  s = Valid();
  s.agents[0].radius_m = 0;
  s.agents[1].speed_mps = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Keys(s), (V{"agents[0].radius_m", "agents[1].speed_mps"}));
  s = Valid();
  s.agents[0].velocity_enu_mps = Eigen::Vector3d::Zero();
  EXPECT_EQ(Keys(s), V{"agents[0].velocity_enu_mps"});
  s = Valid();
  s.agents[0].waypoints_enu_m.clear();
  EXPECT_EQ(Keys(s), V{"agents[0].waypoints_enu_m"});
  s = Valid();
  s.agents.clear();
  EXPECT_EQ(Keys(s), V{"agents"});
  s = Valid();
  s.agents.resize(1001, s.agents[0]);
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    s.agents[i].name = "A" + std::to_string(i);
    s.agents[i].position_enu_m = {10.0 * static_cast<double>(i), 0, 0};
    s.agents[i].waypoints_enu_m = {{10.0 * static_cast<double>(i), 100, 0}};
  }
  EXPECT_EQ(Keys(s), V{"agents"});
}

TEST(ValidateScenario, WaypointInsideTheStartSphere) {
  // radius 2.5 + tolerance 2.0 = 4.5: 4.5 m away is inside, 4.6 m is not.
  Scenario s = Valid();
  s.agents[0].waypoints_enu_m = {{0, -245.5, 0}};
  EXPECT_EQ(Keys(s), std::vector<std::string>{"agents[0].waypoints_enu_m[0]"});
  s.agents[0].waypoints_enu_m = {{0, -245.4, 0}};
  EXPECT_TRUE(ValidateScenario(s).empty());
  // Only the first way-point is measured from the start.
  s.agents[0].waypoints_enu_m = {{0, 0, 0}, {0, -250, 0}};
  EXPECT_TRUE(ValidateScenario(s).empty());
}

TEST(ValidateScenario, AgentsStartingInsideEachOther) {
  Scenario s = Valid();
  s.agents[1].position_enu_m = {0, -245.0, 0};  // 5 m = 2.5 + 2.5: touching counts
  s.agents[1].waypoints_enu_m = {{0, 300, 0}};
  const auto issues = ValidateScenario(s);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key_path, "agents[1].position_enu_m");
  EXPECT_EQ(issues[0].message.rfind("starts inside agents[0] (centre distance 5 m", 0), 0u) << issues[0].message;
  s.agents[1].position_enu_m = {0, -244.9, 0};
  EXPECT_TRUE(ValidateScenario(s).empty());
}

TEST(InitialState, PitchAndYawFromTheDirectionSpeedFromTheSpec) {
  AgentSpec a = Agent("A", {1, 2, 3}, {3, 3, 3 * std::sqrt(2.0)}, {100, 100, 100});  // 45 deg up, yaw 45 deg
  a.speed_mps = 20.0;
  const AgentState st = InitialState(a, 7);
  EXPECT_EQ(st.id, 7u);
  EXPECT_EQ(st.position_enu_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(st.attitude_rad.x(), 0.0, 0.0);
  EXPECT_NEAR(st.attitude_rad.y(), kPi / 4, 1e-12);
  EXPECT_NEAR(st.attitude_rad.z(), kPi / 4, 1e-12);
  EXPECT_NEAR(st.velocity_enu_mps.norm(), 20.0, 1e-12);
  EXPECT_TRUE(st.velocity_enu_mps.normalized().isApprox(a.velocity_enu_mps.normalized(), 1e-12));
  EXPECT_EQ(st.status, AgentStatus::kActive);
  EXPECT_EQ(st.waypoint_index, 0u);
  EXPECT_TRUE(st.rates_radps.isZero(0.0));
}

TEST(Perturbed, SeededKeepsSpeedAndMovesByTheSigmas) {
  Scenario s = Valid();
  const Scenario a = Perturbed(s, 5);
  const Scenario b = Perturbed(s, 5);
  const Scenario c = Perturbed(s, 6);
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    EXPECT_EQ(a.agents[i].position_enu_m, b.agents[i].position_enu_m);
    EXPECT_EQ(a.agents[i].velocity_enu_mps, b.agents[i].velocity_enu_mps);
    EXPECT_NE(a.agents[i].position_enu_m, c.agents[i].position_enu_m);
    EXPECT_EQ(a.agents[i].speed_mps, s.agents[i].speed_mps);  // cruise speed unchanged
    EXPECT_EQ(a.agents[i].waypoints_enu_m, s.agents[i].waypoints_enu_m);
  }
  s.perturbation.position_sigma_m = 0.0;
  s.perturbation.velocity_sigma_mps = 0.0;
  const Scenario none = Perturbed(s, 5);
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    EXPECT_EQ(none.agents[i].position_enu_m, s.agents[i].position_enu_m);
    EXPECT_TRUE(none.agents[i].velocity_enu_mps.isApprox(s.agents[i].velocity_enu_mps, 1e-15));
  }
}

// Property: over many seeds the position offsets have mean 0 and the
// configured standard deviation per axis.
TEST(Perturbed, OffsetsHaveTheConfiguredSigma) {
  Scenario s = Valid();
  s.agents.resize(1);
  s.perturbation.position_sigma_m = 3.0;
  double sum = 0.0, sum2 = 0.0;
  const int n = 4000;
  for (int seed = 0; seed < n; ++seed) {
    const Eigen::Vector3d d =
        Perturbed(s, static_cast<std::uint64_t>(seed)).agents[0].position_enu_m - s.agents[0].position_enu_m;
    for (int k = 0; k < 3; ++k) {
      sum += d[k];
      sum2 += d[k] * d[k];
    }
  }
  const double mean = sum / (3.0 * n);
  const double sd = std::sqrt(sum2 / (3.0 * n) - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.1);  // 5 standard errors (3 / sqrt(12000) = 0.027)
  EXPECT_NEAR(sd, 3.0, 0.1);
}

}  // namespace
}  // namespace uavsim::core
