#include "core/simulator.hpp"

#include <algorithm>
#include <stdexcept>

namespace uavsim::core {

std::vector<AgentState> InitialStates(const Scenario& scenario, std::uint64_t seed, bool perturb) {
  const Scenario s = perturb ? Perturbed(scenario, seed) : scenario;
  std::vector<AgentState> out;
  out.reserve(s.agents.size());
  for (std::uint32_t i = 0; i < s.agents.size(); ++i) out.push_back(InitialState(s.agents[i], i));
  return out;
}

std::vector<Observed> ObservationsFor(const Scenario& scenario, const std::vector<AgentState>& at_k,
                                      std::uint32_t self) {
  std::vector<Observed> out;
  out.reserve(at_k.size());
  for (const AgentState& s : at_k) {
    if (s.id == self || !s.IsActive()) continue;
    out.push_back({s, scenario.agents.at(s.id).radius_m});
  }
  return out;
}

Lockstep::Lockstep(const Scenario& scenario, std::uint64_t seed, std::vector<AgentState> initial)
    : scenario_(scenario), states_(std::move(initial)), tracker_(scenario, seed, states_) {
  for (std::uint32_t i = 0; i < states_.size(); ++i) {
    if (states_[i].id != i) throw std::invalid_argument("Lockstep: initial states must be in id order");
  }
  UpdateFinished();
}

double Lockstep::time_s() const { return static_cast<double>(k_) * scenario_.dt_s; }

std::vector<std::uint32_t> Lockstep::Active() const {
  std::vector<std::uint32_t> out;
  for (const AgentState& s : states_) {
    if (s.IsActive()) out.push_back(s.id);
  }
  return out;
}

std::vector<Event> Lockstep::Complete(const std::vector<AgentState>& next) {
  if (finished_) throw std::logic_error("Lockstep::Complete: the run has finished");
  std::vector<AgentState> at_k1 = states_;
  std::vector<bool> got(states_.size(), false);
  for (const AgentState& s : next) {
    if (s.id >= states_.size() || !states_[s.id].IsActive() || got[s.id]) {
      throw std::invalid_argument("Lockstep::Complete: unexpected state of agent " + std::to_string(s.id));
    }
    got[s.id] = true;
    at_k1[s.id] = s;
  }
  for (const AgentState& s : states_) {
    if (s.IsActive() && !got[s.id]) {
      throw std::invalid_argument("Lockstep::Complete: missing state of agent " + std::to_string(s.id));
    }
  }
  std::vector<Event> events = tracker_.Advance(k_, states_, at_k1);
  states_ = std::move(at_k1);
  ++k_;
  UpdateFinished();
  return events;
}

Event Lockstep::MarkLost(std::uint32_t agent) {
  if (agent >= states_.size()) throw std::invalid_argument("Lockstep::MarkLost: unknown agent");
  states_[agent].status = AgentStatus::kLost;
  Event e = tracker_.MarkLost(k_, agent);
  UpdateFinished();
  return e;
}

void Lockstep::UpdateFinished() {
  const bool any_active = std::any_of(states_.begin(), states_.end(), [](const AgentState& s) { return s.IsActive(); });
  if (!any_active || k_ >= scenario_.StepCount()) finished_ = true;
}

Outcome Lockstep::Finish() const {
  EndReason reason = EndReason::kTimeLimit;
  const bool all_arrived = std::all_of(states_.begin(), states_.end(),
                                       [](const AgentState& s) { return s.status == AgentStatus::kArrived; });
  const bool any_active = std::any_of(states_.begin(), states_.end(), [](const AgentState& s) { return s.IsActive(); });
  if (aborted_) {
    reason = EndReason::kAborted;
  } else if (all_arrived) {
    reason = EndReason::kAllArrived;
  } else if (!any_active) {
    reason = EndReason::kNoActiveAgents;
  }
  return tracker_.Finish(k_, reason);
}

RunResult RunInProcess(const Scenario& scenario, std::uint64_t seed, const RunOptions& options,
                       const std::function<void(const StepRecord&)>& on_step) {
  Lockstep lockstep(scenario, seed, InitialStates(scenario, seed, options.perturb));
  std::vector<AgentController> controllers;
  controllers.reserve(scenario.agents.size());
  for (std::uint32_t i = 0; i < scenario.agents.size(); ++i) {
    controllers.emplace_back(i, scenario.agents[i], scenario.algorithm, scenario.dt_s, scenario.waypoint_tolerance_m,
                             seed);
  }
  RunResult result;
  auto emit = [&](StepRecord&& rec) {
    if (on_step) on_step(rec);
    if (options.keep_states) result.steps.push_back(std::move(rec));
  };
  emit(StepRecord{0, lockstep.states(), {}, std::vector<double>(scenario.agents.size(), 0.0)});

  std::vector<AgentState> next;
  std::vector<Decision> decisions(scenario.agents.size());
  std::vector<double> compute_us(scenario.agents.size(), 0.0);
  while (!lockstep.finished()) {
    next.clear();
    std::fill(compute_us.begin(), compute_us.end(), 0.0);
    const std::vector<std::uint32_t> active = lockstep.Active();
    for (std::uint32_t id : active) {
      const double t0 = options.now_us ? options.now_us() : 0.0;
      StepOutput out = controllers[id].Step(lockstep.states()[id], ObservationsFor(scenario, lockstep.states(), id));
      if (options.now_us) compute_us[id] = options.now_us() - t0;
      next.push_back(out.next);
      if (options.keep_decisions) decisions[id] = std::move(out.decision);
    }
    std::vector<Event> events = lockstep.Complete(next);
    result.events.insert(result.events.end(), events.begin(), events.end());
    if (options.keep_states || on_step) {
      StepRecord rec{lockstep.step(), lockstep.states(), {}, compute_us};
      if (options.keep_decisions) rec.decisions = decisions;
      emit(std::move(rec));
    }
    if (options.keep_decisions) std::fill(decisions.begin(), decisions.end(), Decision{});
  }
  result.outcome = lockstep.Finish();
  return result;
}

}  // namespace uavsim::core
