#include "core/separation_assembler.hpp"

#include <algorithm>

namespace uavsim::core {

void SeparationAssembler::SetScenario(const Scenario& scenario) {
  if (!scenario_) scenario_ = scenario;
}

void SeparationAssembler::StartAt(std::uint64_t step) {
  if (step <= next_step_) return;
  next_step_ = step;
  ticks_.erase(ticks_.begin(), ticks_.lower_bound(step));
  states_.erase(states_.begin(), states_.lower_bound(step));
}

void SeparationAssembler::AddTick(std::uint64_t step, std::vector<std::uint32_t> active) {
  if (step < next_step_) return;
  ticks_[step] = std::move(active);
}

void SeparationAssembler::AddState(std::uint64_t step, const AgentState& state) {
  if (step < next_step_) return;
  states_[step][state.id] = state;
}

SeparationAssembler::Ready SeparationAssembler::Check(double now_s, bool give_up) {
  if (ticks_.empty()) return Ready::kNo;
  const auto& [k, active] = *ticks_.begin();
  const auto at = states_.find(k);
  const bool complete = std::all_of(active.begin(), active.end(), [&](std::uint32_t id) {
    return at != states_.end() && at->second.count(id) > 0;
  });
  if (complete) return Ready::kComplete;
  if (give_up) return Ready::kGiveUp;
  // The deadline runs from when a later step (or the end) is known.
  const bool later = ticks_.size() > 1 || ended_;
  if (!later) {
    blocked_step_.reset();
    return Ready::kNo;
  }
  if (blocked_step_ != k) {
    blocked_step_ = k;
    blocked_since_s_ = now_s;
  }
  return now_s - blocked_since_s_ >= gap_after_s_ ? Ready::kGiveUp : Ready::kNo;
}

SeparationAssembler::Step SeparationAssembler::Measure() {
  const auto it = ticks_.begin();
  const std::uint64_t k = it->first;
  // Steps before this one whose ticks never came (a reader matched late).
  if (k > next_step_) AddGap(next_step_, k - 1);
  const std::size_t n = scenario_->agents.size();
  std::vector<AgentState> at_k(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    at_k[i].id = i;
    at_k[i].status = AgentStatus::kLost;  // not active at k: not measured
  }
  const auto samples = states_.find(k);  // absent if no agent was active
  for (std::uint32_t id : it->second) {
    if (id < n) at_k[id] = samples->second.at(id);
  }
  Step out{k, static_cast<double>(k) * scenario_->dt_s, RunTracker::Separations(*scenario_, at_k)};
  blocked_step_.reset();
  next_step_ = k + 1;
  ticks_.erase(it);
  states_.erase(states_.begin(), states_.upper_bound(k));
  return out;
}

void SeparationAssembler::Skip() {
  const auto it = ticks_.begin();
  const std::uint64_t k = it->first;
  AddGap(next_step_, k);
  blocked_step_.reset();
  next_step_ = k + 1;
  ticks_.erase(it);
  states_.erase(states_.begin(), states_.upper_bound(k));
}

void SeparationAssembler::AddGap(std::uint64_t from, std::uint64_t to) {
  if (!gaps_.empty() && gaps_.back().second + 1 == from) {
    gaps_.back().second = to;
  } else {
    gaps_.emplace_back(from, to);
  }
}

}  // namespace uavsim::core
