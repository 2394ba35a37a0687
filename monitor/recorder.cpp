#include "monitor/recorder.hpp"

#include <algorithm>

#include "core/hex.hpp"
#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"
#include "record/record_reader.hpp"

namespace uavsim::monitor {

namespace {

using core::Hex16;

record::WriterOptions Options() {
  record::WriterOptions o;
  o.created_by = std::string("uavsim-monitor ") + UAVSIM_VERSION + " (" + UAVSIM_GIT_REVISION + ")";
  return o;
}

bool SameEvent(const core::Event& a, const core::Event& b) {
  return a.type == b.type && a.step == b.step && a.agent_a == b.agent_a && a.agent_b == b.agent_b &&
         a.index == b.index && a.time_s == b.time_s;
}

}  // namespace

Recorder::Recorder(const std::string& path, spdlog::logger& log) : log_(log), writer_(path, Options()) {}

Recorder::~Recorder() {
  for (auto it = runs_.begin(); it != runs_.end();) {
    Run& r = it->second;
    const std::uint64_t id = it->first;
    ++it;
    if (!r.summary || !r.steps) continue;
    try {
      Drain(r, true);
      Close(id, r);
    } catch (const std::exception& e) {
      log_.error("run {}: {}", Hex16(id), e.what());
    }
  }
}

bool Recorder::Begun(std::uint64_t run_id) const {
  const auto it = runs_.find(run_id);
  return it != runs_.end() && it->second.steps.has_value();
}

void Recorder::BeginRun(const RunInfo& info) {
  Run& r = runs_[info.run_id];
  if (r.steps) return;
  r.info = info;
  r.scenario = loader::LoadScenarioText(info.scenario_yaml, "run " + Hex16(info.run_id));
  if (!Continue(r)) {
    record::RunInfo ri;
    ri.config_yaml = loader::ScenarioToYaml(*r.scenario);
    ri.seed = info.seed;
    ri.perturbed = info.perturb;
    ri.source = "distributed";
    ri.source_run_id = Hex16(info.run_id);
    ri.software_version = UAVSIM_VERSION;
    ri.git_revision = UAVSIM_GIT_REVISION;
    r.record_id = writer_.BeginRun(*r.scenario, ri);
    // Step 0: the initial states every agent must start from (the world
    // checks each agent's state 0 against them bit for bit).
    r.steps.emplace(*r.scenario, core::InitialStates(*r.scenario, info.seed, info.perturb));
  }
  for (StepObserver* o : observers_) o->OnRunBegin(r.info, *r.scenario);
  std::vector<core::Event> early;
  early.swap(r.early_events);
  for (const core::Event& e : early) Record(r, e);
  Drain(r, false);
}

bool Recorder::Continue(Run& r) {
  const record::RecordReader reader(writer_.path());
  const std::string source_id = Hex16(r.info.run_id);
  for (const record::RunRow& row : reader.Runs()) {
    if (row.source_run_id != source_id || row.status != "running") continue;
    const std::vector<core::StepRecord> steps = reader.Steps(row.run_id);
    if (steps.empty() || steps.back().states.size() != r.scenario->agents.size()) continue;
    for (const core::StepRecord& rec : steps) r.hasher.Add(rec.step, rec.states);
    r.record_id = row.run_id;
    r.steps.emplace(*r.scenario, steps.back().step, steps.back().states);
    r.recorded_events = reader.Events(row.run_id);
    for (const core::Event& e : r.recorded_events) {
      if (e.type == core::EventType::kLost) r.steps->AddLost(e.agent_a, e.step);
    }
    writer_.ResumeRun(row.run_id, *r.scenario, steps.back().step, steps.back().states);
    log_.warn("run {}: continuing record run {} after its last committed step {}", source_id, row.run_id,
              steps.back().step);
    return true;
  }
  return false;
}

bool Recorder::AddState(std::uint64_t run_id, std::uint64_t step, const core::AgentState& state, double compute_time_s,
                        const core::Decision& decision) {
  const auto it = runs_.find(run_id);
  if (it == runs_.end() || !it->second.steps) return false;
  Run& r = it->second;
  // Step 0 is the initial states, recorded at BeginRun.
  if (step == 0) return r.steps->next_step() <= 1;
  const bool kept = r.steps->AddState(step, core::StepAssembler::Sample{state, compute_time_s, decision});
  Drain(r, false);
  return kept;
}

void Recorder::AddEvent(std::uint64_t run_id, const core::Event& event) {
  Run& r = runs_[run_id];
  r.info.run_id = run_id;
  if (!r.steps) {
    r.early_events.push_back(event);  // recorded at BeginRun
    return;
  }
  Record(r, event);
  Drain(r, false);
}

void Recorder::Record(Run& r, const core::Event& event) {
  if (event.type == core::EventType::kLost) r.steps->AddLost(event.agent_a, event.step);
  if (event.type == core::EventType::kRunEnded) r.ended_event = true;
  // A continued run gets the world's recent events again: skip those recorded.
  const bool recorded = std::any_of(r.recorded_events.begin(), r.recorded_events.end(),
                                    [&](const core::Event& e) { return SameEvent(e, event); });
  // Like the in-process record: the end of the run is the runs row, not an event.
  if (!recorded && event.type != core::EventType::kRunEnded) writer_.AddEvents(r.record_id, {event});
  for (StepObserver* o : observers_) o->OnEvent(r.info.run_id, event);
}

void Recorder::SetOutcome(std::uint64_t run_id, const RunSummary& summary) {
  const auto it = runs_.find(run_id);
  if (it == runs_.end() || !it->second.steps) {
    log_.warn("run {}: outcome of a run never assigned: not recorded", Hex16(run_id));
    if (it != runs_.end()) runs_.erase(it);
    return;
  }
  Run& r = it->second;
  if (r.summary) return;
  r.summary = summary;
  r.steps->SetEnd(summary.outcome.steps);
  Drain(r, false);
}

void Recorder::SetRejected(std::uint64_t run_id, const std::string& rejected_samples) {
  const auto it = runs_.find(run_id);
  if (it != runs_.end() && it->second.summary) it->second.summary->rejected_samples = rejected_samples;
}

void Recorder::Drain(Run& r, bool give_up) {
  const std::uint64_t id = r.info.run_id;
  r.steps->Poll(
      give_up,
      [&](const core::StepAssembler::Step& s) {
        writer_.AddStep(r.record_id, s.record);
        r.hasher.Add(s.record.step, s.record.states);
        for (StepObserver* o : observers_) o->OnStep(id, s);
      },
      [&](const core::StepAssembler::Gap& g, bool trailing) {
        // A hole before a recorded step is recorded by the writer with that
        // step ("steps not received"); the steps up to the end, here.
        if (trailing) writer_.MarkGap(r.record_id, g.first, g.second, "states not received before the deadline");
        log_.warn("run {}: steps {}..{}: states not received before the deadline, recorded as a gap", Hex16(id),
                  g.first, g.second);
        for (StepObserver* o : observers_) o->OnGap(id, g);
      });
}

bool Recorder::Service(std::uint64_t run_id, bool give_up) {
  const auto it = runs_.find(run_id);
  if (it == runs_.end()) return true;
  Run& r = it->second;
  if (!r.steps) return false;
  Drain(r, give_up && r.summary.has_value());
  if (!r.summary || !r.steps->done() || (!r.ended_event && !give_up)) return false;
  Close(run_id, r);
  return true;
}

void Recorder::Close(std::uint64_t run_id, Run& r) {
  const RunSummary summary = *r.summary;
  if (r.hasher.value() != summary.outcome.state_hash) {
    log_.warn("run {}: the recorded states hash to {}, the run's state hash is {}", Hex16(run_id),
              Hex16(r.hasher.value()), Hex16(summary.outcome.state_hash));
  }
  record::MonitorNotes notes;
  notes.wall_time_s = summary.wall_time_s;
  notes.agents_lost = summary.agents_lost;
  notes.rejected_samples = summary.rejected_samples;
  writer_.SetMonitorNotes(r.record_id, notes);
  writer_.EndRun(r.record_id, summary.outcome);
  log_.info("run {} recorded: {} steps, {} collisions, {} lost, hash {}, {} gaps -> {}", Hex16(run_id),
            summary.outcome.steps, summary.outcome.collisions, summary.agents_lost, Hex16(summary.outcome.state_hash),
            r.steps->gaps().size(), Location(run_id));
  for (StepObserver* o : observers_) o->OnRunEnd(run_id, summary);
  runs_.erase(run_id);
}

std::string Recorder::Location(std::uint64_t run_id) const {
  const auto it = runs_.find(run_id);
  if (it == runs_.end() || !it->second.steps) return writer_.path();
  return writer_.path() + " (run " + std::to_string(it->second.record_id) + ")";
}

}  // namespace uavsim::monitor
