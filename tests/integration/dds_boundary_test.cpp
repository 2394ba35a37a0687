// The DDS boundary without a network: conversions are bit-exact, validation
// rejects what it must and counts it, the monitor's JSON summary is
// well-formed, profiles load or fail loudly, and the /dev/shm cleaner
// removes only what it can attribute. (Fast; candidates for tests/unit/dds/.)
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "cli/shm_cleanup.hpp"
#include "dds/conversions.hpp"
#include "dds/dds_error.hpp"
#include "dds/node_options.hpp"
#include "dds/profiles.hpp"
#include "dds/validation.hpp"
#include "monitor/file_recorder.hpp"
#include "tests/integration/process_harness.hpp"

namespace uavsim::dds {
namespace {

core::AgentState SomeState() {
  core::AgentState s;
  s.id = 3;
  s.position_enu_m = {0.1 + 0.2, -250.0, 1e-300};
  s.velocity_enu_mps = {12.727922061357855, -0.0, 3.0};
  s.attitude_rad = {0.01, -0.2, 3.141592653589793};
  s.rates_radps = {1e-17, 0.0, -0.5};
  s.status = core::AgentStatus::kArrived;
  s.waypoint_index = 2;
  return s;
}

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

core::Decision SomeDecision() {
  core::Decision d;
  d.avoiding = true;
  d.heading_error_rad = -0.25;
  d.elevation_error_rad = 0.125;
  d.accel_cmd_radps2 = {0.0, 0.1 + 0.2, -1e-9};
  core::ObstacleDecision a;
  a.obstacle_id = 0;
  a.tracked = a.threat = a.conflict = a.used = true;
  a.tau_s = core::Interval(1.5, std::numeric_limits<double>::infinity());
  a.r_res_m = core::Interval(-3.0, 7.25);
  core::ObstacleDecision b;
  b.obstacle_id = 2;
  b.head_on = true;  // intervals empty
  d.obstacles = {a, b};
  return d;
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

TEST(Profiles, MissingFileIsAnError) {
  EXPECT_THROW(LoadProfiles("/nonexistent/uavsim_profiles.xml"), ProfileError);
}

TEST(Profiles, FileWithoutTheNamedProfilesIsAnError) {
  const std::string path = std::string(UAVSIM_TEST_OUT_DIR) + "/empty_profiles.xml";
  std::filesystem::create_directories(UAVSIM_TEST_OUT_DIR);
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<dds xmlns=\"http://www.eprosima.com/XMLSchemas/"
                         "fastRTPS_Profiles\"><profiles></profiles></dds>\n";
  EXPECT_THROW(LoadProfiles(path), ProfileError);
}

TEST(Profiles, TheShippedFileLoads) {
  EXPECT_NO_THROW(LoadProfiles(itest::SourceDir() + "/config/dds/uavsim_profiles.xml"));
}

TEST(Monitor, SummaryJsonHasTheOutcome) {
  monitor::RunSummary s;
  s.outcome.scenario = "q\"uote";
  s.outcome.state_hash = 0xabcULL;
  core::Event lost;
  lost.type = core::EventType::kLost;
  lost.agent_a = 2;
  s.events.push_back(lost);
  s.agents_lost = 1;
  const std::string j = monitor::SummaryJson(0x10, s);
  EXPECT_NE(j.find("\"run_id\": \"0000000000000010\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"state_hash\": \"0000000000000abc\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"scenario\": \"q\\\"uote\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"type\": \"lost\""), std::string::npos) << j;
}

TEST(ShmCleaner, RemovesOnlyWhatIsAttributable) {
  namespace fs = std::filesystem;
  const std::string dir = std::string(UAVSIM_TEST_OUT_DIR) + "/fake_shm";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto touch = [&](const std::string& n) { std::ofstream(dir + "/" + n) << "x"; };
  touch("fastrtps_port7400");                 // domain 0: not ours, and old
  const cli::ShmCleaner cleaner(1, dir);      // domain 1: ports 7650..7899
  touch("fastrtps_port7660");                 // ours
  touch("sem.fastrtps_port7661_mutex");       // ours
  touch("fastrtps_port7410");                 // another domain's
  touch("fast_datasharing_01.0f.78.fd.39.30.aa.bb.00.00.00.00_0.0.3.3");  // pid 0x3039 = 12345
  touch("fast_datasharing_01.0f.78.fd.3a.30.aa.bb.00.00.00.00_0.0.3.3");  // pid 12346: not a child
  touch("fastrtps_0123456789abcdef");         // unlocked segment
  touch("fastrtps_0123456789abcdef_el");
  const auto removed = cleaner.Clean({12345});
  EXPECT_EQ(removed.size(), 5u);
  EXPECT_TRUE(fs::exists(dir + "/fastrtps_port7400"));
  EXPECT_TRUE(fs::exists(dir + "/fastrtps_port7410"));
  EXPECT_TRUE(fs::exists(dir + "/fast_datasharing_01.0f.78.fd.3a.30.aa.bb.00.00.00.00_0.0.3.3"));
  EXPECT_FALSE(fs::exists(dir + "/fastrtps_port7660"));
  EXPECT_FALSE(fs::exists(dir + "/fastrtps_0123456789abcdef"));
}

}  // namespace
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

TEST(NodeOptions, LossPercentParsedAndForwarded) {
  NodeOptions options;
  CLI::App app;
  AddSharedNodeOptions(app, options);
  app.parse(std::vector<std::string>{"7", "--loss-percent"});  // CLI11 parses a reversed vector
  EXPECT_EQ(options.loss_percent, 7);
  EXPECT_EQ(ForwardedNodeArgs(options), (std::vector<std::string>{"--loss-percent", "7"}));
  NodeOptions none;
  EXPECT_TRUE(ForwardedNodeArgs(none).empty()) << "no loss: nothing forwarded";
  CLI::App bad;
  NodeOptions o2;
  AddSharedNodeOptions(bad, o2);
  EXPECT_THROW(bad.parse(std::vector<std::string>{"101", "--loss-percent"}), CLI::ParseError);
}

}  // namespace uavsim::dds
