// RunRecorder on plain files under one directory, one folder per run:
//   <dir>/run-<run id hex>/scenario.yaml     effective scenario
//   <dir>/run-<run id hex>/separations.csv   step,time_s,agent_a,agent_b,distance_m,clearance_m
//   <dir>/run-<run id hex>/events.csv        type,step,time_s,agent_a,agent_b,index,distance_m
//   <dir>/run-<run id hex>/summary.json      the outcome and every event
// CSV files are appended to (a monitor restarted mid-run continues them and
// measures from the step after the last one recorded); CSV lines are
// flushed to the kernel as they are written; summary.json is
// written to a temporary file and renamed, so it is either whole or absent.
// Throws std::runtime_error naming the path when a file cannot be written.
#pragma once

#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "monitor/run_recorder.hpp"

namespace uavsim::monitor {

class FileRecorder : public RunRecorder {
 public:
  explicit FileRecorder(std::string dir);
  ~FileRecorder() override;

  void BeginRun(const RunInfo& info) override;
  void RecordSeparations(std::uint64_t run_id, std::uint64_t step, double time_s,
                         const std::vector<core::PairSeparation>& pairs) override;
  void RecordEvent(std::uint64_t run_id, const core::Event& event) override;
  void RecordSummary(std::uint64_t run_id, const RunSummary& summary) override;
  std::string Location(std::uint64_t run_id) const override;
  std::optional<std::uint64_t> LastRecordedStep(std::uint64_t run_id) const override;

 private:
  struct Files {
    std::FILE* separations = nullptr;
    std::FILE* events = nullptr;
  };
  Files& Open(std::uint64_t run_id);
  std::string dir_;
  std::map<std::uint64_t, Files> runs_;
};

// The summary as JSON text (also used by tests).
std::string SummaryJson(std::uint64_t run_id, const RunSummary& summary);

}  // namespace uavsim::monitor
