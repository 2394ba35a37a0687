// The per-run files of a distributed run, exported from the run record (the
// monitor writes only the record): `uavsim export RECORD --run-files DIR`
// and `uavsim run SCENARIO --out DIR` write, for each run,
//   DIR/run-<world run id>/scenario.yaml     effective scenario
//   DIR/run-<world run id>/separations.csv   step,time_s,agent_a,agent_b,distance_m,clearance_m
//   DIR/run-<world run id>/events.csv        type,step,time_s,agent_a,agent_b,index,distance_m
//   DIR/run-<world run id>/summary.json      the outcome, the monitor's counts and every event
// (<world run id> is the record's source_run_id; in-process runs, which have
// none, use their record run id in 16 hex digits). Numbers are printed with
// 17 significant digits, so they read back as the same doubles. Files are
// written to a temporary name and renamed: each is whole or absent.
// Throws RecordError naming the path when a file cannot be written.
#pragma once

#include <cstdint>
#include <string>

#include "record/record_reader.hpp"

namespace uavsim::record {

// "run-<id>" of run `run_id`.
std::string RunFilesName(const RunRow& run);
// Writes the four files of run `run_id` into `dir` (created if needed).
void WriteRunFiles(const RecordReader& reader, std::int64_t run_id, const std::string& dir);

// The files' texts (also used by tests).
std::string SeparationsCsv(const RecordReader& reader, std::int64_t run_id);
std::string EventsCsv(const RecordReader& reader, std::int64_t run_id);
std::string SummaryJson(const RecordReader& reader, std::int64_t run_id);

}  // namespace uavsim::record
