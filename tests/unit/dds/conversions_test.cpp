// dds/conversions: core <-> wire types cross bit for bit.
#include "dds/conversions.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "dds/validation.hpp"
#include "tests/unit/dds/dds_test_util.hpp"

namespace uavsim::dds {
namespace {

using test::SomeDecision;
using test::SomeState;

TEST(Conversions, StateRoundTripIsBitExact) {
  const core::AgentState s = SomeState();
  const wire::State w = ToWire(s, 42, 7, 0.001);
  EXPECT_EQ(w.run_id(), 42u);
  EXPECT_EQ(w.step(), 7u);
  const core::AgentState back = FromWire(w);
  EXPECT_TRUE(back == s);
  EXPECT_TRUE(std::signbit(back.velocity_enu_mps.y()));
}

TEST(Conversions, OutcomeRoundTrip) {
  core::Outcome o;
  o.scenario = "s";
  o.seed = 9;
  o.steps = 100;
  o.state_hash = 0x0123456789abcdefULL;
  o.end_reason = core::EndReason::kNoActiveAgents;
  o.pairs.push_back({0, 1, 10.5, 5.5, 3.25, 1});
  core::AgentOutcome a;
  a.id = 1;
  a.name = "A2";
  a.waypoint_times_s = {1.5, 2.5};
  a.final_status = core::AgentStatus::kLost;
  o.agents.push_back(a);
  const core::Outcome back = FromWire(ToWire(o, 5, 1.0, 1));
  EXPECT_EQ(back.state_hash, o.state_hash);
  EXPECT_EQ(back.end_reason, o.end_reason);
  ASSERT_EQ(back.pairs.size(), 1u);
  EXPECT_EQ(back.pairs[0].min_clearance_m, 5.5);
  ASSERT_EQ(back.agents.size(), 1u);
  EXPECT_EQ(back.agents[0].waypoint_times_s, a.waypoint_times_s);
  EXPECT_EQ(back.agents[0].final_status, core::AgentStatus::kLost);
}

TEST(Conversions, DecisionRoundTripIsExact) {
  const core::Decision d = SomeDecision();
  const wire::State w = ToWire(SomeState(), 42, 7, 0.0, &d);
  const core::Decision back = DecisionFromWire(w);
  EXPECT_EQ(back.avoiding, d.avoiding);
  EXPECT_EQ(back.heading_error_rad, d.heading_error_rad);
  EXPECT_EQ(back.elevation_error_rad, d.elevation_error_rad);
  EXPECT_EQ(back.accel_cmd_radps2, d.accel_cmd_radps2);
  ASSERT_EQ(back.obstacles.size(), 2u);
  EXPECT_TRUE(back.obstacles[0].tracked && back.obstacles[0].threat && back.obstacles[0].conflict &&
              back.obstacles[0].used && !back.obstacles[0].head_on);
  EXPECT_EQ(back.obstacles[0].tau_s.lo(), 1.5);
  EXPECT_EQ(back.obstacles[0].tau_s.hi(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.obstacles[0].r_res_m.lo(), -3.0);
  EXPECT_EQ(back.obstacles[1].obstacle_id, 2u);
  EXPECT_TRUE(back.obstacles[1].head_on && !back.obstacles[1].tracked);
  EXPECT_TRUE(back.obstacles[1].tau_s.IsEmpty());
  EXPECT_TRUE(back.obstacles[1].r_res_m.IsEmpty());
  EXPECT_FALSE(CheckState(w, 42, 4, {7, 8}));
}

}  // namespace
}  // namespace uavsim::dds
