// Evaluating a checks file against runs of a run record, for `uavsim check`.
//
// Every run checked first gets two checks of its own: `complete` (the run
// ended: status 'complete') and `states_recorded` (every step recorded, no
// gaps, and the recorded states hash to the run's state hash). Then each
// expectation of the file, per run, in a fixed order; `max_collided_runs`
// once over all runs checked.
//
// Bad input: a pair name in min_clearance_m that a run does not have throws
// loader::ConfigError naming the file position and the pairs the run has.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "loader/checks_loader.hpp"
#include "record/record_reader.hpp"

namespace uavsim::cli {

struct CheckResult {
  std::int64_t run_id = 0;  // 0 for checks over all runs
  std::string name;         // e.g. "min_clearance_m A1-A2"
  bool pass = false;
  std::string measured;  // the measured value against the expectation
};

std::vector<CheckResult> EvaluateChecks(const loader::Checks& checks, const record::RecordReader& reader,
                                        const std::vector<std::int64_t>& run_ids);

}  // namespace uavsim::cli
