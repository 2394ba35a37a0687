// The world process's report on its stdout, typed: one line per record,
//   outcome run=<16 hex> scenario=<text> seed=<n> steps=<n> duration_s=<x>
//           collisions=<n> waypoints=<reached>/<total> lost=<n> end=<reason>
//           state_hash=<16 hex> wall_s=<x> steps_per_s=<x> rejected=<n>
//   progress <step> <total>
//   join-failed agents=<joined>/<wanted> monitors=<joined>/<wanted>
// formatted here for the world and parsed here for the launcher and the
// tests, so that the two sides cannot drift. A value that is empty or holds
// a space, '=', '"', '\' or a control byte is written double-quoted with
// \" \\ \n \r \t \xhh escapes (other bytes, UTF-8 included, as they are), so
// any scenario name round-trips. Numbers are written in their shortest exact
// form (a parsed report equals the formatted one).
//
// Also the one human summary of a run that `uavsim run` prints in both run
// modes (in-process and distributed): "outcome: ...", "state hash: <16 hex>",
// "wall time: ...".
//
// Parse* return nullopt for a line of another kind or a malformed one (a
// missing or repeated key, a number that does not parse, an open quote);
// unknown keys are ignored.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/hex.hpp"  // Hex16, the one 16-hex-digit formatter
#include "core/run_tracker.hpp"

namespace uavsim::core {

struct WorldOutcomeReport {
  std::uint64_t run_id = 0;
  std::string scenario;
  std::uint64_t seed = 0;
  std::uint64_t steps = 0;
  double duration_s = 0.0;  // simulated
  std::uint32_t collisions = 0;
  std::uint32_t waypoints_reached = 0;
  std::uint32_t waypoints_total = 0;
  std::uint32_t lost = 0;  // agents declared lost
  std::string end;         // ToString(EndReason)
  std::uint64_t state_hash = 0;
  double wall_s = 0.0;
  double steps_per_s = 0.0;
  std::uint64_t rejected = 0;  // state samples rejected at the DDS boundary

  bool operator==(const WorldOutcomeReport& o) const;
};

struct WorldProgressReport {
  std::uint64_t step = 0;
  std::uint64_t total = 0;
  bool operator==(const WorldProgressReport& o) const { return step == o.step && total == o.total; }
};

struct WorldJoinFailedReport {
  std::uint64_t agents = 0;
  std::uint64_t agents_wanted = 0;
  std::uint64_t monitors = 0;
  std::uint64_t monitors_wanted = 0;
  bool operator==(const WorldJoinFailedReport& o) const;
};

// The report of a finished run from its outcome (lost agents, wall time and
// rejected samples are the world's to add).
WorldOutcomeReport OutcomeReportOf(const Outcome& outcome, std::uint64_t run_id, std::uint32_t lost, double wall_s,
                                   std::uint64_t rejected);

// One line each, without the trailing newline.
std::string FormatReport(const WorldOutcomeReport& r);
std::string FormatReport(const WorldProgressReport& r);
std::string FormatReport(const WorldJoinFailedReport& r);

std::optional<WorldOutcomeReport> ParseOutcomeReport(const std::string& line);
std::optional<WorldProgressReport> ParseProgressReport(const std::string& line);
std::optional<WorldJoinFailedReport> ParseJoinFailedReport(const std::string& line);

// The outcome's key/value pairs in line order, values unquoted ("run" ->
// "00ab...", "waypoints" -> "2/2").
std::vector<std::pair<std::string, std::string>> ReportFields(const WorldOutcomeReport& r);

// Quoting of one value (see above) and its inverse; Unquote returns nullopt
// for a malformed quoted value.
std::string QuoteReportValue(const std::string& value);
std::optional<std::string> UnquoteReportValue(const std::string& text);

// The human summary of a run, both run modes (the in-process run prints its
// per-pair and per-agent lines before it):
//   outcome: s2_head_on seed 1: 139 steps (34.750 s simulated), 0 collisions, way-points 2/2, 0 lost, end all_arrived
//   state hash: 55e905f9d2434322
//   wall time: 0.156 s (899.6 steps/s)
std::string FormatRunSummary(const WorldOutcomeReport& r);

}  // namespace uavsim::core
