// dds/validation: what the DDS boundary rejects, and how it is counted.
#include "dds/validation.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "dds/conversions.hpp"
#include "tests/unit/dds/dds_test_util.hpp"

namespace uavsim::dds {
namespace {

using test::SomeDecision;
using test::SomeState;

TEST(Validation, StateRejections) {
  const wire::State good = ToWire(SomeState(), 42, 7, 0.0);
  EXPECT_FALSE(CheckState(good, 42, 4, {7, 8}));
  EXPECT_EQ(CheckState(good, 41, 4, {7, 8}), Reject::kWrongRun);
  EXPECT_EQ(CheckState(good, 42, 3, {7, 8}), Reject::kUnknownAgent);
  EXPECT_EQ(CheckState(good, 42, 4, {8, 9}), Reject::kStaleStep);
  EXPECT_EQ(CheckState(good, 42, 4, {5, 6}), Reject::kFutureStep);
  wire::State nan = good;
  nan.position_enu_m().x(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(CheckState(nan, 42, 4, {7, 8}), Reject::kNonFinite);
  wire::State inf = good;
  inf.rates_radps().z(std::numeric_limits<double>::infinity());
  EXPECT_EQ(CheckState(inf, 42, 4, {7, 8}), Reject::kNonFinite);
  wire::State status = good;
  status.status(9);
  EXPECT_EQ(CheckState(status, 42, 4, {7, 8}), Reject::kBadValue);
}

TEST(Validation, DecisionRejections) {
  const core::Decision d = SomeDecision();
  const wire::State good = ToWire(SomeState(), 42, 7, 0.0, &d);  // agent 3 of 4
  wire::State x = good;
  x.decision().heading_error_rad(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(CheckState(x, 42, 4, {7, 8}), Reject::kNonFinite);
  x = good;
  x.decision().obstacles()[1].obstacle_id(3);  // itself
  EXPECT_EQ(CheckState(x, 42, 4, {7, 8}), Reject::kBadValue);
  x = good;
  x.decision().obstacles()[1].obstacle_id(9);
  EXPECT_EQ(CheckState(x, 42, 4, {7, 8}), Reject::kUnknownAgent);
  x = good;
  x.decision().obstacles()[0].r_res_lo_m(8.0);  // lo > hi
  EXPECT_EQ(CheckState(x, 42, 4, {7, 8}), Reject::kBadValue);
  x = good;
  x.decision().obstacles()[0].tau_hi_s(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(CheckState(x, 42, 4, {7, 8}), Reject::kBadValue);
  x = good;
  x.decision().obstacles()[0].flags(0x80);
  EXPECT_EQ(CheckState(x, 42, 4, {7, 8}), Reject::kBadValue);
  x = good;
  x.decision().obstacles().resize(4);  // more obstacles than other agents
  EXPECT_EQ(CheckState(x, 42, 4, {7, 8}), Reject::kBadValue);
}

TEST(Validation, TickAndEventRejections) {
  wire::Tick t;
  t.run_id(1);
  t.step(3);
  t.time_s(0.75);
  t.active({0, 2});
  t.command(wire::TICK_STEP);
  EXPECT_FALSE(CheckTick(t, 1, 3));
  EXPECT_EQ(CheckTick(t, 2, 3), Reject::kWrongRun);
  EXPECT_EQ(CheckTick(t, 1, 2), Reject::kUnknownAgent);
  t.active({2, 0});
  EXPECT_EQ(CheckTick(t, 1, 3), Reject::kBadValue);
  t.command(wire::TICK_SHUTDOWN);
  EXPECT_FALSE(CheckTick(t, 99, 3)) << "shutdown applies to every run";

  t.command(wire::TICK_STEP);
  std::vector<std::uint32_t> huge(100000);
  for (std::uint32_t i = 0; i < huge.size(); ++i) huge[i] = i;
  t.active(huge);
  EXPECT_EQ(CheckTick(t, 1, 3), Reject::kOversized);
  t.active({0, 1, 2, 2});
  EXPECT_EQ(CheckTick(t, 1, 3), Reject::kOversized) << "more entries than agents";

  core::Event e;
  e.type = core::EventType::kCollision;
  e.agent_a = 0;
  e.agent_b = 5;
  EXPECT_EQ(CheckEvent(ToWire(e, 1), 1, 3), Reject::kUnknownAgent);
  e.agent_b = 1;
  e.time_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(CheckEvent(ToWire(e, 1), 1, 3), Reject::kNonFinite);
}

TEST(Validation, CounterSummary) {
  RejectCounter c;
  EXPECT_EQ(c.Summary(), "none");
  c.Count(Reject::kWrongRun);
  c.Count(Reject::kWrongRun);
  c.Count(Reject::kStaleStep);
  EXPECT_EQ(c.total(), 3u);
  EXPECT_EQ(c.Summary(), "wrong-run 2, stale-step 1");
}

TEST(Validation, RejectCounterCountsPerKindAndSource) {
  RejectCounter c;
  EXPECT_EQ(c.Summary(), "none");
  EXPECT_TRUE(c.Count(Reject::kForeignWriter, "aa"));
  EXPECT_FALSE(c.Count(Reject::kNonFinite, "aa")) << "a source is new only once";
  EXPECT_TRUE(c.Count(Reject::kOversized, "bb"));
  c.Count(Reject::kForeignWriter);
  EXPECT_EQ(c.total(), 4u);
  EXPECT_EQ(c.sources(), 2u);
  EXPECT_EQ(c.Summary(), "non-finite 1, foreign-writer 2, oversized 1");
  c.Reset();
  EXPECT_EQ(c.total(), 0u);
  EXPECT_TRUE(c.Count(Reject::kWrongRun, "aa"));
}

}  // namespace
}  // namespace uavsim::dds
