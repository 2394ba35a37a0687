// The referee: collisions on the segment between samples, way-point events,
// separations and the state hash.
#include "core/run_tracker.hpp"

#include <gtest/gtest.h>

#include "tests/unit/core/two_agents.hpp"

namespace uavsim::core {
namespace {

Scenario TwoAgents() { return testing::TwoAgents({Eigen::Vector3d(1000, 0, 0), Eigen::Vector3d(2000, 0, 0)}); }

AgentState S(std::uint32_t id, Eigen::Vector3d p) {
  AgentState s;
  s.id = id;
  s.position_enu_m = p;
  return s;
}

TEST(ClosestApproach, FindsTheMinimumBetweenSamples) {
  // Crossing at 36 m/s: 9 m per step, samples 4.5 m either side of the meeting point.
  const SegmentApproach ca = ClosestApproach({-4.5, 0, 0}, {4.5, 0, 0}, {4.5, 1, 0}, {-4.5, 1, 0});
  EXPECT_NEAR(ca.distance_m, 1.0, 1e-12);
  EXPECT_NEAR(ca.fraction, 0.5, 1e-12);
}

TEST(RunTracker, FlyThroughBetweenSamplesIsACollision) {
  const Scenario sc = TwoAgents();
  std::vector<AgentState> k0{S(0, {-4.5, 0, 0}), S(1, {4.5, 1, 0})};
  std::vector<AgentState> k1{S(0, {4.5, 0, 0}), S(1, {-4.5, 1, 0})};
  RunTracker t(sc, 1, k0);
  // At both samples the centres are 9.06 m apart (no contact)...
  EXPECT_GT((k0[0].position_enu_m - k0[1].position_enu_m).norm(), 5.0);
  EXPECT_GT((k1[0].position_enu_m - k1[1].position_enu_m).norm(), 5.0);
  const std::vector<Event> ev = t.Advance(0, k0, k1);
  ASSERT_EQ(ev.size(), 1u);  // ...but the segments pass 1 m apart.
  EXPECT_EQ(ev[0].type, EventType::kCollision);
  EXPECT_NEAR(ev[0].time_s, 0.125, 1e-12);
  EXPECT_NEAR(ev[0].distance_m, 1.0, 1e-12);
  const Outcome o = t.Finish(1, EndReason::kTimeLimit);
  EXPECT_EQ(o.collisions, 1u);
  EXPECT_NEAR(o.pairs[0].min_clearance_m, 1.0 - 5.0, 1e-12);
  EXPECT_EQ(o.agents[0].collisions, 1u);
}

TEST(RunTracker, ContinuingContactCountsOnce) {
  const Scenario sc = TwoAgents();
  std::vector<AgentState> a{S(0, {0, 0, 0}), S(1, {3, 0, 0})};
  RunTracker t(sc, 1, a);
  EXPECT_EQ(t.Advance(0, a, a).size(), 1u);
  EXPECT_EQ(t.Advance(1, a, a).size(), 0u);
  EXPECT_EQ(t.Finish(2, EndReason::kTimeLimit).collisions, 1u);
}

TEST(RunTracker, WaypointAndArrivalEvents) {
  const Scenario sc = TwoAgents();
  std::vector<AgentState> k0{S(0, {0, 0, 0}), S(1, {0, 100, 0})};
  std::vector<AgentState> k1 = k0;
  k1[0].waypoint_index = 1;
  RunTracker t(sc, 1, k0);
  std::vector<Event> ev = t.Advance(0, k0, k1);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].type, EventType::kWaypoint);
  EXPECT_EQ(ev[0].index, 0u);
  std::vector<AgentState> k2 = k1;
  k2[0].waypoint_index = 2;
  k2[0].status = AgentStatus::kArrived;
  ev = t.Advance(1, k1, k2);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[1].type, EventType::kArrived);
  const Outcome o = t.Finish(2, EndReason::kTimeLimit);
  EXPECT_EQ(o.agents[0].waypoints_reached, 2u);
  EXPECT_DOUBLE_EQ(o.agents[0].waypoint_times_s[1], 0.5);
  EXPECT_EQ(o.waypoints_total, 4u);
}

TEST(StateHasher, ChangesWithAnyBitAndIsOrderSensitive) {
  std::vector<AgentState> a{S(0, {1, 2, 3}), S(1, {4, 5, 6})};
  StateHasher h1, h2, h3;
  h1.Add(0, a);
  h2.Add(0, a);
  EXPECT_EQ(h1.value(), h2.value());
  a[1].position_enu_m.z() = std::nextafter(6.0, 7.0);
  h3.Add(0, a);
  EXPECT_NE(h1.value(), h3.value());
  StateHasher h4;
  h4.Add(1, {S(0, {1, 2, 3}), S(1, {4, 5, 6})});
  EXPECT_NE(h1.value(), h4.value());  // the step number is part of the hash
}

}  // namespace
}  // namespace uavsim::core
