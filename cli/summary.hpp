// Human-readable summary of a run's outcome for `uavsim run`. Both run modes
// print core::FormatRunSummary (core/world_report.hpp): the outcome line,
// "state hash: <16 hex>" and the wall time; the in-process run, which holds
// the whole outcome, adds the per-pair and per-agent lines below.
#pragma once

#include <cstdint>
#include <string>

#include "core/run_tracker.hpp"
#include "core/scenario.hpp"

namespace uavsim::cli {

// Scenario, seed and agents; duration and end; per pair the minimum
// clearance (and centre distance) and when, collisions; per agent the
// way-points reached and when, final status. One line each.
std::string FormatOutcomeDetails(const core::Scenario& scenario, const core::Outcome& outcome);

// The whole summary of an in-process run that took `wall_s`.
std::string FormatInProcessOutcome(const core::Scenario& scenario, const core::Outcome& outcome, double wall_s);

// The state hash as 16 lower-case hex digits.
std::string HashHex(std::uint64_t hash);  // core::Hex16

}  // namespace uavsim::cli
