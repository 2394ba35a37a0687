#include "monitor/db_recorder.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>

#include "loader/scenario_loader.hpp"
#include "record/record_reader.hpp"

namespace uavsim::monitor {

namespace {

record::WriterOptions Options() {
  record::WriterOptions o;
  o.created_by = std::string("uavsim-monitor ") + UAVSIM_VERSION + " (" + UAVSIM_GIT_REVISION + ")";
  return o;
}

std::string Hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, v);
  return buf;
}

}  // namespace

DbRecorder::DbRecorder(const std::string& path) : writer_(path, Options()) {}

DbRecorder::~DbRecorder() {
  // Outcomes whose last states never came: write them anyway (the record's
  // gaps/hash then fail `uavsim check`, which is the truth).
  for (auto& [id, r] : runs_) {
    if (!r.outcome) continue;
    try {
      writer_.EndRun(r.record_id, *r.outcome);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "uavsim-monitor: run %s: %s\n", Hex(id).c_str(), e.what());
    }
  }
}

void DbRecorder::BeginRun(const RunInfo& info) {
  Run& r = runs_[info.run_id];
  if (r.scenario) return;
  r.scenario = loader::LoadScenarioText(info.scenario_yaml, "run " + Hex(info.run_id));
  record::RunInfo ri;
  ri.config_yaml = loader::ScenarioToYaml(*r.scenario);
  ri.seed = info.seed;
  ri.perturbed = info.perturb;
  ri.source = "distributed";
  ri.source_run_id = Hex(info.run_id);
  ri.software_version = UAVSIM_VERSION;
  ri.git_revision = UAVSIM_GIT_REVISION;
  const std::vector<core::Event> early = std::move(r.early_events);
  r.early_events.clear();
  if (!Resume(info, r)) {
    r.record_id = writer_.BeginRun(*r.scenario, ri);
    // Step 0: the initial states every agent must start from (the world
    // checks each agent's state 0 against them bit for bit).
    r.current = core::InitialStates(*r.scenario, info.seed, info.perturb);
    WriteStep(r, core::StepRecord{0, r.current, {}, std::vector<double>(r.current.size(), 0.0)});
  }
  for (const core::Event& e : early) RecordEvent(info.run_id, e);
  WriteCompleteSteps(info.run_id, r);
}

bool DbRecorder::Resume(const RunInfo& info, Run& r) {
  const record::RecordReader reader(writer_.path());
  for (const record::RunRow& row : reader.Runs()) {
    if (row.source_run_id != Hex(info.run_id) || row.status != "running") continue;
    const std::vector<core::StepRecord> steps = reader.Steps(row.run_id);
    if (steps.empty() || steps.back().states.size() != r.scenario->agents.size()) continue;
    for (const core::StepRecord& rec : steps) r.hasher.Add(rec.step, rec.states);
    r.record_id = row.run_id;
    r.current = steps.back().states;
    r.next_step = steps.back().step + 1;
    r.recorded_events = reader.Events(row.run_id);
    for (const core::Event& e : r.recorded_events) {
      if (e.type == core::EventType::kLost) r.lost[e.agent_a] = e.step;
    }
    writer_.ResumeRun(row.run_id, *r.scenario, steps.back().step, r.current);
    std::fprintf(stderr, "uavsim-monitor: run %s: continuing record run %lld after its last committed step %llu\n",
                 Hex(info.run_id).c_str(), static_cast<long long>(row.run_id),
                 static_cast<unsigned long long>(steps.back().step));
    return true;
  }
  return false;
}

void DbRecorder::RecordSeparations(std::uint64_t, std::uint64_t, double, const std::vector<core::PairSeparation>&) {
  // The writer computes the separations of every step it is given.
}

void DbRecorder::RecordEvent(std::uint64_t run_id, const core::Event& event) {
  Run& r = runs_[run_id];
  if (event.type == core::EventType::kLost) r.lost[event.agent_a] = event.step;
  // Like the in-process record: the end of the run is the runs row, not an
  // event.
  const auto same = [&](const core::Event& e) {
    return e.type == event.type && e.step == event.step && e.agent_a == event.agent_a && e.agent_b == event.agent_b &&
           e.index == event.index && e.time_s == event.time_s;
  };
  // A resumed run gets the world's recent events again: skip those recorded.
  const bool recorded = std::any_of(r.recorded_events.begin(), r.recorded_events.end(), same);
  if (!r.scenario) {
    r.early_events.push_back(event);  // written at BeginRun
    return;
  }
  if (!recorded && event.type != core::EventType::kRunEnded) writer_.AddEvents(r.record_id, {event});
  WriteCompleteSteps(run_id, r);
}

void DbRecorder::RecordState(std::uint64_t run_id, std::uint64_t step, const core::AgentState& state,
                             double compute_time_s, const core::Decision& decision) {
  if (step == 0) return;  // step 0 is written at BeginRun
  Run& r = runs_[run_id];
  if (r.scenario && step < r.next_step) return;
  r.states[step][state.id] = Sample{state, compute_time_s, decision};
  WriteCompleteSteps(run_id, r);
}

// Step `step` from the states at step-1 (r.current): every agent active
// there needs its state `step` or its `lost` event at step-1 or before;
// agents not active are carried unchanged. Nothing if one is missing.
std::optional<core::StepRecord> DbRecorder::Assemble(const Run& r, std::uint64_t step) const {
  const std::size_t n = r.current.size();
  const auto at = r.states.find(step);
  core::StepRecord rec{step, r.current, std::vector<core::Decision>(n), std::vector<double>(n, 0.0)};
  for (std::uint32_t id = 0; id < n; ++id) {
    if (!r.current[id].IsActive()) continue;  // arrived or lost: carried unchanged
    const auto lost = r.lost.find(id);
    if (lost != r.lost.end() && lost->second < step) {
      rec.states[id].status = core::AgentStatus::kLost;  // as core::Lockstep::MarkLost
      continue;
    }
    if (at == r.states.end()) return std::nullopt;
    const auto s = at->second.find(id);
    if (s == at->second.end()) return std::nullopt;
    rec.states[id] = s->second.state;
    rec.compute_us[id] = s->second.compute_time_s * 1e6;
    rec.decisions[id] = s->second.decision;
  }
  return rec;
}

void DbRecorder::WriteCompleteSteps(std::uint64_t run_id, Run& r) {
  if (!r.scenario) return;
  while (!r.outcome || r.next_step <= r.outcome->steps) {
    if (std::none_of(r.current.begin(), r.current.end(), [](const auto& s) { return s.IsActive(); })) break;
    const std::optional<core::StepRecord> rec = Assemble(r, r.next_step);
    if (!rec) break;
    r.states.erase(r.states.begin(), r.states.upper_bound(rec->step));
    WriteStep(r, *rec);
  }
  FinishIfDone(run_id, r);
}

void DbRecorder::WriteStep(Run& r, const core::StepRecord& rec) {
  writer_.AddStep(r.record_id, rec);
  r.hasher.Add(rec.step, rec.states);
  r.current = rec.states;
  r.next_step = rec.step + 1;
}

void DbRecorder::RecordSummary(std::uint64_t run_id, const RunSummary& summary) {
  Run& r = runs_[run_id];
  if (!r.scenario) {
    std::fprintf(stderr, "uavsim-monitor: run %s: outcome of a run never assigned: not recorded\n",
                 Hex(run_id).c_str());
    runs_.erase(run_id);
    return;
  }
  r.outcome = summary.outcome;
  WriteCompleteSteps(run_id, r);
}

void DbRecorder::FinishIfDone(std::uint64_t run_id, Run& r) {
  if (!r.outcome || r.next_step <= r.outcome->steps) return;
  if (r.hasher.value() != r.outcome->state_hash) {
    std::fprintf(stderr, "uavsim-monitor: run %s: the recorded states hash to %s, the run's state hash is %s\n",
                 Hex(run_id).c_str(), Hex(r.hasher.value()).c_str(), Hex(r.outcome->state_hash).c_str());
  }
  writer_.EndRun(r.record_id, *r.outcome);
  runs_.erase(run_id);
}

std::string DbRecorder::Location(std::uint64_t run_id) const {
  const auto it = runs_.find(run_id);
  if (it == runs_.end() || !it->second.scenario) return writer_.path();
  return writer_.path() + " (run " + std::to_string(it->second.record_id) + ")";
}

bool DbRecorder::Busy(std::uint64_t run_id) const {
  const auto it = runs_.find(run_id);
  return it != runs_.end() && it->second.outcome.has_value();
}

// Writes every later step whose states are all in (the writer records the
// holes as gaps), then the outcome. The recomputed hash then differs from
// the run's, and `uavsim check` says so.
void DbRecorder::GiveUp(std::uint64_t run_id) {
  const auto it = runs_.find(run_id);
  if (it == runs_.end() || !it->second.outcome) return;
  Run& r = it->second;
  // Later steps whose states are all in (relative to the last written
  // one): the writer records the holes before them as gaps.
  for (const auto& entry : r.states) {
    const std::uint64_t step = entry.first;
    if (step < r.next_step || step > r.outcome->steps) continue;
    if (const std::optional<core::StepRecord> rec = Assemble(r, step)) WriteStep(r, *rec);
  }
  if (r.next_step <= r.outcome->steps) {
    writer_.MarkGap(r.record_id, r.next_step, r.outcome->steps, "states not received before the deadline");
  }
  std::fprintf(stderr, "uavsim-monitor: run %s: states missing, recorded with gaps\n", Hex(run_id).c_str());
  writer_.EndRun(r.record_id, *r.outcome);
  runs_.erase(it);
}

}  // namespace uavsim::monitor
