#include "core/step_assembler.hpp"

#include <algorithm>

namespace uavsim::core {

StepAssembler::StepAssembler(const Scenario& scenario, std::vector<AgentState> initial)
    : scenario_(scenario), current_(std::move(initial)) {
  Step s;
  s.record = StepRecord{0, current_, {}, std::vector<double>(current_.size(), 0.0)};
  s.time_s = 0.0;
  s.separations = RunTracker::Separations(scenario_, current_);
  initial_ = std::move(s);
}

StepAssembler::StepAssembler(const Scenario& scenario, std::uint64_t last_step, std::vector<AgentState> last_states)
    : scenario_(scenario), current_(std::move(last_states)), next_step_(last_step + 1) {}

bool StepAssembler::AddState(std::uint64_t step, Sample sample) {
  if (step == 0 || step < next_step_) return false;
  const std::uint32_t id = sample.state.id;
  samples_[step][id] = std::move(sample);
  return true;
}

void StepAssembler::AddLost(std::uint32_t agent, std::uint64_t step) { lost_[agent] = step; }

void StepAssembler::SetEnd(std::uint64_t last_step) { end_ = last_step; }

bool StepAssembler::AnyActive() const {
  return std::any_of(current_.begin(), current_.end(), [](const AgentState& s) { return s.IsActive(); });
}

std::optional<StepAssembler::Step> StepAssembler::Assemble(std::uint64_t step) const {
  const std::size_t n = current_.size();
  const auto at = samples_.find(step);
  Step out;
  out.record = StepRecord{step, current_, std::vector<Decision>(n), std::vector<double>(n, 0.0)};
  for (std::uint32_t id = 0; id < n; ++id) {
    if (!current_[id].IsActive()) continue;  // arrived or lost: carried unchanged
    const auto lost = lost_.find(id);
    if (lost != lost_.end() && lost->second < step) {
      out.record.states[id].status = AgentStatus::kLost;  // as core::Lockstep::MarkLost
      continue;
    }
    if (at == samples_.end()) return std::nullopt;
    const auto s = at->second.find(id);
    if (s == at->second.end()) return std::nullopt;
    out.record.states[id] = s->second.state;
    out.record.compute_us[id] = s->second.compute_time_s * 1e6;
    out.record.decisions[id] = s->second.decision;
  }
  out.time_s = static_cast<double>(step) * scenario_.dt_s;
  out.separations = RunTracker::Separations(scenario_, out.record.states);
  return out;
}

void StepAssembler::Emitted(const Step& s) {
  current_ = s.record.states;
  next_step_ = s.record.step + 1;
  samples_.erase(samples_.begin(), samples_.upper_bound(s.record.step));
}

void StepAssembler::AddGap(std::uint64_t from, std::uint64_t to) {
  if (!gaps_.empty() && gaps_.back().second + 1 == from) {
    gaps_.back().second = to;
  } else {
    gaps_.emplace_back(from, to);
  }
}

}  // namespace uavsim::core
