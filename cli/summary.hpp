// Human-readable summary of a run's outcome, shared by the in-process and
// the distributed `uavsim run`.
#pragma once

#include <string>

#include "core/run_tracker.hpp"
#include "core/scenario.hpp"

namespace uavsim::cli {

// Minimum clearance per pair, collisions, way-points reached and when, the
// duration, the end reason and the state hash (16 hex digits).
std::string FormatOutcome(const core::Scenario& scenario, const core::Outcome& outcome);

// The state hash as 16 lower-case hex digits.
std::string HashHex(std::uint64_t hash);  // core::Hex16

}  // namespace uavsim::cli
