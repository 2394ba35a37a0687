// RecordReader: reads a run record (record/SCHEMA.md) for `uavsim check`,
// `uavsim export` and tests. Opens the file read-only; a writer may be
// appending at the same time (WAL), the reader sees its committed steps.
//
// Bad input: a missing file, a file that is not a uavsim record, or one with
// a newer schema throws RecordError naming the path; an unknown run id
// throws std::invalid_argument naming it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/run_tracker.hpp"
#include "core/simulator.hpp"
#include "record/record_error.hpp"

namespace uavsim::record {

// The outcome columns of a run: present once EndRun wrote them.
struct RunOutcome {
  std::string end_reason;  // core::ToString(EndReason)
  std::uint64_t steps = 0;
  double duration_s = 0.0;
  std::uint32_t collisions = 0;
  std::uint32_t waypoints_reached = 0;
  std::string state_hash;  // 16 lower-case hex digits
};

struct RunRow {
  std::int64_t run_id = 0;
  std::string scenario;
  std::string config_yaml;
  std::uint64_t seed = 0;
  bool perturbed = false;
  std::string source;
  std::string source_run_id;  // empty if none
  std::string software_version;
  std::string git_revision;
  double dt_s = 0.0;
  std::uint32_t agent_count = 0;
  std::string started_at;
  std::string ended_at;  // empty while running
  std::string status;    // running | complete | aborted
  std::uint32_t waypoints_total = 0;
  std::optional<RunOutcome> outcome;
};

struct AgentRow {
  std::uint32_t agent = 0;
  std::string name;
  double radius_m = 0.0;
  std::uint32_t waypoints_reached = 0;
  std::uint32_t waypoints_total = 0;
  std::vector<double> waypoint_times_s;
  std::uint32_t collisions = 0;
  std::string final_status;
};

// What the monitor counted about a distributed run beyond the outcome
// (table monitor_notes; absent for in-process runs and older records).
struct MonitorNotes {
  double wall_time_s = 0.0;       // the world's wall time of the run
  std::uint32_t agents_lost = 0;  // agents the world declared lost
  std::string rejected_samples;   // the monitor's validation counters, e.g. "none", "stale-step 2"
};

// One row of the separations table.
struct SeparationRow {
  std::uint64_t step = 0;
  double time_s = 0.0;
  std::uint32_t agent_a = 0;
  std::uint32_t agent_b = 0;
  double distance_m = 0.0;
  double clearance_m = 0.0;
};

struct GapRow {
  std::uint64_t from_step = 0;
  std::uint64_t to_step = 0;
  std::string reason;
};

// The largest compute time of one agent step in a run.
struct ComputeMax {
  double compute_us = 0.0;
  std::uint64_t step = 0;
  std::uint32_t agent = 0;
  std::uint64_t samples = 0;  // agent steps that carry a compute time
};

class RecordReader {
 public:
  explicit RecordReader(const std::string& path);
  ~RecordReader();
  RecordReader(const RecordReader&) = delete;
  RecordReader& operator=(const RecordReader&) = delete;

  std::vector<RunRow> Runs() const;  // run_id order
  RunRow Run(std::int64_t run_id) const;
  std::vector<AgentRow> Agents(std::int64_t run_id) const;             // agent order
  std::vector<core::PairSeparation> Pairs(std::int64_t run_id) const;  // (a, b) order
  std::vector<core::Event> Events(std::int64_t run_id) const;          // step order
  std::vector<GapRow> Gaps(std::int64_t run_id) const;
  std::vector<SeparationRow> Separations(std::int64_t run_id) const;  // (step, a, b) order
  // The monitor's notes of a distributed run (nullopt if none).
  std::optional<MonitorNotes> Notes(std::int64_t run_id) const;
  // The run whose source_run_id (the world's run id) is `source_run_id`, if any.
  std::optional<std::int64_t> FindBySourceRunId(const std::string& source_run_id) const;
  // Every recorded step: states (id order) and compute times (0 where not
  // recorded); decisions are not read back.
  std::vector<core::StepRecord> Steps(std::int64_t run_id) const;
  // Fills each step's decisions (per agent, id order: commands and the
  // per-obstacle decisions) from the decisions and commands tables; agents
  // without rows at a step get an empty Decision. A run recorded without
  // decisions leaves every step's decisions empty and returns false.
  bool ReadDecisions(std::int64_t run_id, std::vector<core::StepRecord>& steps) const;
  // The state hash (core::StateHasher) of the recorded states: equal to the
  // run's state_hash when every step was recorded exactly.
  std::uint64_t HashOfStates(std::int64_t run_id) const;
  std::optional<ComputeMax> MaxComputeUs(std::int64_t run_id) const;

  // The tables of the schema, in SCHEMA.md order.
  static const std::vector<std::string>& Tables();
  // One table as CSV (RFC 4180): a header row, NULL as an empty field, reals
  // in shortest round-trip form. Throws std::invalid_argument for a name not
  // in Tables().
  void WriteCsv(const std::string& table, std::ostream& out) const;

  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::string path_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavsim::record
