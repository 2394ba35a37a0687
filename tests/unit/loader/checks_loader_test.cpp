// The checks-file loader: every key read, strictness errors naming
// file:line:column and the key path, and the shipped config/checks files.
#include "loader/checks_loader.hpp"

#include <gtest/gtest.h>

#include "loader/scenario_loader.hpp"

namespace uavsim::loader {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    LoadChecksText(text, "c.yaml");
  } catch (const loader::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ChecksLoader, ReadsEveryKey) {
  const Checks c = LoadChecksText(
      "no_collision: true\n"
      "min_clearance_m: {A1-A2: 3.0, default: 2}\n"
      "waypoints_reached_by_s: 60\n"
      "state_hash: \"0123456789ABCDEF\"\n"
      "max_compute_us_per_step: 1000\n"
      "end_reason: all_arrived\n"
      "max_collided_runs: 4\n",
      "c.yaml");
  EXPECT_EQ(c.no_collision, true);
  EXPECT_EQ(c.min_clearance_default_m, 2.0);
  ASSERT_EQ(c.min_clearance_pairs.size(), 1u);
  EXPECT_EQ(c.min_clearance_pairs[0].pair, "A1-A2");
  EXPECT_EQ(c.min_clearance_pairs[0].clearance_m, 3.0);
  EXPECT_EQ(c.min_clearance_pairs[0].where, "c.yaml:2:19: min_clearance_m.A1-A2");
  EXPECT_EQ(c.waypoints_reached_by_s, 60.0);
  EXPECT_EQ(c.state_hash, "0123456789abcdef");
  EXPECT_EQ(c.max_compute_us_per_step, 1000.0);
  EXPECT_EQ(c.end_reason, "all_arrived");
  EXPECT_EQ(c.max_collided_runs, 4u);
}

TEST(ChecksLoader, ScalarClearanceAppliesToEveryPair) {
  const Checks c = LoadChecksText("min_clearance_m: 2.5\n", "c.yaml");
  EXPECT_EQ(c.min_clearance_default_m, 2.5);
  EXPECT_TRUE(c.min_clearance_pairs.empty());
}

TEST(ChecksLoader, ErrorsNameFileLineColumnAndKeyPath) {
  EXPECT_EQ(ErrorOf("no_collision: true\nno_colision: true\n"),
            "c.yaml:2:1: no_colision: unknown key, expected one of: no_collision, min_clearance_m, "
            "waypoints_reached_by_s, state_hash, max_compute_us_per_step, end_reason, max_collided_runs "
            "(got no_colision)");
  EXPECT_EQ(ErrorOf("no_collision: 3\n"), "c.yaml:1:1: no_collision: must be true or false (got 3)");
  EXPECT_EQ(ErrorOf("min_clearance_m:\n  A1-A2: \"3\"\n"),
            "c.yaml:2:3: min_clearance_m.A1-A2: must be a number (got \"3\")");
  EXPECT_EQ(ErrorOf("min_clearance_m:\n  A1: 3\n"),
            "c.yaml:2:3: min_clearance_m.A1: must be 'default' or a pair of agent names 'A1-A2' (got A1)");
  EXPECT_EQ(ErrorOf("min_clearance_m: [1, 2]\n"),
            "c.yaml:1:1: min_clearance_m: must be a number (every pair) or a mapping {A1-A2: 3.0, default: 2.0} "
            "(got [1, 2])");
  EXPECT_EQ(ErrorOf("state_hash: 12ab\n"),
            "c.yaml:1:1: state_hash: must be 16 hex digits, e.g. \"6429645d15c2606a\" (got 12ab)");
  EXPECT_EQ(ErrorOf("end_reason: arrived\n"),
            "c.yaml:1:1: end_reason: must be one of: all_arrived, time_limit, no_active_agents, aborted (got arrived)");
  EXPECT_EQ(ErrorOf("waypoints_reached_by_s: -1\n"), "c.yaml:1:1: waypoints_reached_by_s: must be > 0 (got -1)");
  EXPECT_EQ(ErrorOf("max_compute_us_per_step: .inf\n"),
            "c.yaml:1:1: max_compute_us_per_step: must be finite (got .inf)");
  EXPECT_EQ(ErrorOf("max_collided_runs: 1.5\n"),
            "c.yaml:1:1: max_collided_runs: must be an unsigned integer (got 1.5)");
  EXPECT_EQ(ErrorOf("state_hash: a\nstate_hash: b\n"), "c.yaml:2:1: state_hash: duplicate key (got state_hash)");
  EXPECT_EQ(ErrorOf("{}\n"), "c.yaml:1:1: (document): must hold at least one check (got {})");
  EXPECT_EQ(ErrorOf("- 1\n"), "c.yaml:1:1: (document): must be a mapping (got [1])");
  EXPECT_EQ(ErrorOf(""), "c.yaml:1:1: (document): must be a mapping (got an empty document)");
  EXPECT_EQ(ErrorOf("a: [\n").rfind("c.yaml:", 0), 0u);
}

TEST(ChecksLoader, MissingFileIsAConfigError) {
  EXPECT_THROW(LoadChecksFile("/nonexistent/checks.yaml"), loader::ConfigError);
}

TEST(ChecksLoader, ShippedChecksLoad) {
  for (const char* name : {"s1_intersection", "s2_head_on", "s3_concentric"}) {
    const Checks c = LoadChecksFile(std::string(UAVSIM_SOURCE_DIR) + "/config/checks/" + name + ".yaml");
    EXPECT_TRUE(c.state_hash) << name;
    EXPECT_EQ(c.no_collision, true) << name;
  }
}

}  // namespace
}  // namespace uavsim::loader
