// Evaluating checks against a record: pass and fail with the measured
// value, per-pair names, incomplete runs, and max_collided_runs over runs.
#include "cli/checks.hpp"

#include <gtest/gtest.h>

#include "loader/scenario_loader.hpp"
#include "record/record_writer.hpp"
#include "tests/unit/record/record_test_util.hpp"

namespace uavsim::cli {
namespace {

using record::testing::SyntheticStep;
using record::testing::TempRecordPath;
using record::testing::TwoAgents;

// Run 1: complete, no collision, clearance 95 m, way-points at 20 s and 25 s.
// Run 2: complete with one collision. Run 3: still running (cut short).
std::string MakeRecord() {
  const std::string path = TempRecordPath("checks");
  record::RecordWriter w(path);
  const core::Scenario s = TwoAgents();
  for (int run = 0; run < 3; ++run) {
    const std::int64_t id = w.BeginRun(s, record::RunInfo{});
    core::StateHasher h;
    for (std::uint64_t k = 0; k <= 3; ++k) {
      w.AddStep(id, SyntheticStep(k));
      h.Add(k, SyntheticStep(k).states);
    }
    if (run == 2) break;
    core::Outcome o;
    o.end_reason = core::EndReason::kAllArrived;
    o.steps = 3;
    o.collisions = run;
    o.state_hash = h.value();
    o.pairs.push_back({0, 1, 100.0, 95.0, 1.5, static_cast<std::uint32_t>(run)});
    for (std::uint32_t a = 0; a < 2; ++a) {
      core::AgentOutcome ag;
      ag.id = a;
      ag.name = s.agents[a].name;
      ag.waypoints_total = 1;
      ag.waypoints_reached = 1;
      ag.waypoint_times_s = {a == 0 ? 20.0 : 25.0};
      o.agents.push_back(ag);
    }
    w.EndRun(id, o);
  }
  return path;
}

const CheckResult& Find(const std::vector<CheckResult>& rs, std::int64_t run, const std::string& name) {
  for (const CheckResult& r : rs) {
    if (r.run_id == run && r.name == name) return r;
  }
  static const CheckResult kNone{-1, "(missing)", false, ""};
  ADD_FAILURE() << "no check " << name << " for run " << run;
  return kNone;
}

TEST(Checks, PassAndFailWithMeasuredValues) {
  const record::RecordReader r(MakeRecord());
  const loader::Checks c = loader::LoadChecksText(
      "no_collision: true\nmin_clearance_m: {A2-A1: 90, default: 1}\nwaypoints_reached_by_s: 22\n"
      "end_reason: all_arrived\nmax_compute_us_per_step: 12.5\nmax_collided_runs: 0\n",
      "c.yaml");
  const std::vector<CheckResult> rs = EvaluateChecks(c, r, {1, 2});
  EXPECT_TRUE(Find(rs, 1, "complete").pass);
  EXPECT_TRUE(Find(rs, 1, "states_recorded").pass) << Find(rs, 1, "states_recorded").measured;
  EXPECT_TRUE(Find(rs, 1, "no_collision").pass);
  EXPECT_FALSE(Find(rs, 2, "no_collision").pass);
  EXPECT_EQ(Find(rs, 2, "no_collision").measured, "1 collision(s), want none");
  EXPECT_TRUE(Find(rs, 1, "min_clearance_m A2-A1").pass);  // either order of the names
  EXPECT_EQ(Find(rs, 1, "min_clearance_m A2-A1").measured, "95.00 m at t=1.50 s, want >= 90.00 m");
  EXPECT_FALSE(Find(rs, 1, "waypoints_reached_by_s").pass);
  EXPECT_EQ(Find(rs, 1, "waypoints_reached_by_s").measured, "2/2 way-points, last at 25.00 s, want all by 22.00 s");
  EXPECT_TRUE(Find(rs, 1, "end_reason").pass);
  EXPECT_FALSE(Find(rs, 1, "max_compute_us_per_step").pass);  // 14 us at step 3, agent A2
  EXPECT_NE(Find(rs, 1, "max_compute_us_per_step").measured.find("14.0 us (A2, step 3"), std::string::npos);
  EXPECT_FALSE(Find(rs, 0, "max_collided_runs").pass);
  EXPECT_EQ(Find(rs, 0, "max_collided_runs").measured, "1 of 2 runs collided, want <= 0");
  // The pair named explicitly is not checked again by `default`.
  std::size_t clearance_checks = 0;
  for (const CheckResult& x : rs) clearance_checks += x.run_id == 1 && x.name.rfind("min_clearance_m", 0) == 0;
  EXPECT_EQ(clearance_checks, 1u);
}

TEST(Checks, StateHashAndIncompleteRunsFail) {
  const record::RecordReader r(MakeRecord());
  const loader::Checks c = loader::LoadChecksText("state_hash: \"0123456789abcdef\"\nno_collision: true\n", "c.yaml");
  const std::vector<CheckResult> rs = EvaluateChecks(c, r, {1, 3});
  EXPECT_FALSE(Find(rs, 1, "state_hash").pass);
  EXPECT_EQ(Find(rs, 1, "state_hash").measured.substr(16), ", want 0123456789abcdef");
  EXPECT_FALSE(Find(rs, 3, "complete").pass);
  EXPECT_EQ(Find(rs, 3, "complete").measured, "status running");
  EXPECT_FALSE(Find(rs, 3, "states_recorded").pass);
  EXPECT_FALSE(Find(rs, 3, "no_collision").pass);
  EXPECT_EQ(Find(rs, 3, "no_collision").measured, "no outcome (run running)");
}

TEST(Checks, APairNoRunHasIsBadInputNamingTheFilePosition) {
  const record::RecordReader r(MakeRecord());
  const loader::Checks c = loader::LoadChecksText("min_clearance_m:\n  A1-A9: 3\n", "c.yaml");
  try {
    EvaluateChecks(c, r, {1});
    FAIL() << "accepted";
  } catch (const loader::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "c.yaml:2:3: min_clearance_m.A1-A9: run 1 (two_agents) has no pair A1-A9 (pairs: A1-A2)");
  }
}

}  // namespace
}  // namespace uavsim::cli
