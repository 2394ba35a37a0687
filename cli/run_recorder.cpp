#include "cli/run_recorder.hpp"

#include <chrono>
#include <stdexcept>

#include "cli/summary.hpp"
#include "loader/scenario_loader.hpp"

namespace uavsim::cli {

namespace {

record::WriterOptions WriterOptions() {
  record::WriterOptions o;
  o.created_by = std::string("uavsim ") + UAVSIM_VERSION + " (" + UAVSIM_GIT_REVISION + ")";
  return o;
}

}  // namespace

double SteadyNowUs() {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

RunRecorder::RunRecorder(const std::string& record_path, const core::Scenario& scenario, std::uint64_t seed,
                         core::RunOptions& options)
    : scenario_(scenario), seed_(seed), writer_(record_path, WriterOptions()) {
  options.keep_decisions = true;
  options.now_us = SteadyNowUs;
  record::RunInfo info;
  info.config_yaml = loader::ScenarioToYaml(scenario);
  info.seed = seed;
  info.perturbed = options.perturb;
  info.source = "in-process";
  info.software_version = UAVSIM_VERSION;
  info.git_revision = UAVSIM_GIT_REVISION;
  run_id_ = writer_.BeginRun(scenario, info);
}

std::function<void(const core::StepRecord&)> RunRecorder::OnStep() {
  return [this](const core::StepRecord& rec) { Add(rec); };
}

void RunRecorder::Add(const core::StepRecord& rec) {
  std::vector<core::Event> events;
  if (!tracker_) {
    // The first record is step 0: the (possibly perturbed) initial states.
    tracker_.emplace(scenario_, seed_, rec.states);
  } else {
    events = tracker_->Advance(rec.step - 1, previous_, rec.states);
  }
  writer_.AddStep(run_id_, rec);
  writer_.AddEvents(run_id_, events);
  previous_ = rec.states;
}

void RunRecorder::Finish(const core::RunResult& result) {
  if (!tracker_ || tracker_->hash() != result.outcome.state_hash) {
    throw std::logic_error("run record: the recorded states hash to " + HashHex(tracker_ ? tracker_->hash() : 0) +
                           ", the run's state hash is " + HashHex(result.outcome.state_hash));
  }
  writer_.EndRun(run_id_, result.outcome);
}

}  // namespace uavsim::cli
