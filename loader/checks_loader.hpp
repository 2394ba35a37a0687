// Strict loading of a checks file (config/checks/*.yaml) for `uavsim check`:
// the expectations a recorded run must meet. Keys (all optional, at least
// one required):
//   no_collision: true             # true: no collision; false: at least one
//   min_clearance_m: 2.0           # every pair, or per pair by agent names:
//   min_clearance_m: {A1-A2: 3.0, default: 2.0}
//   waypoints_reached_by_s: 60     # every way-point reached by then
//   state_hash: "0123456789abcdef" # 16 hex digits
//   max_compute_us_per_step: 1000  # largest compute time of one agent step
//   end_reason: all_arrived        # all_arrived | time_limit | no_active_agents | aborted
//   max_collided_runs: 0           # over the runs checked
// Unknown keys, wrong types and out-of-range values throw ConfigError with
// one line "file:line:column: key.path: message (got value)", read with the
// same kit and message shape as scenarios (loader/yaml_kit.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace uavsim::loader {

// A per-pair clearance threshold and where the file says it (for errors
// found only against a record, e.g. a pair name no run has).
struct PairClearance {
  std::string pair;  // "A1-A2"
  double clearance_m = 0.0;
  std::string where;  // "file:line:column: min_clearance_m.A1-A2"
};

struct Checks {
  std::string source;
  std::optional<bool> no_collision;
  std::optional<double> min_clearance_default_m;  // pairs not named (or all pairs)
  std::vector<PairClearance> min_clearance_pairs;
  std::optional<double> waypoints_reached_by_s;
  std::optional<std::string> state_hash;  // lower-case
  std::optional<double> max_compute_us_per_step;
  std::optional<std::string> end_reason;
  std::optional<std::uint64_t> max_collided_runs;
};

Checks LoadChecksFile(const std::string& path);
Checks LoadChecksText(const std::string& text, const std::string& source_name);

}  // namespace uavsim::loader
