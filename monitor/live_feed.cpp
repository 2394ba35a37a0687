#include "monitor/live_feed.hpp"

#include <cstdio>

namespace uavsim::monitor {

void LiveFeed::BeginRun(std::uint64_t run_id, const core::Scenario& scenario) {
  run_id_ = run_id;
  active_ = true;
  agents_ = scenario.agents.size();
  samples_.assign(agents_, {});
  last_.assign(agents_, {});
  has_last_.assign(agents_, false);
  events_.clear();
  char label[32];
  std::snprintf(label, sizeof label, "run %016llx", static_cast<unsigned long long>(run_id));
  server_.BeginRun(scenario, label);
}

void LiveFeed::AddState(std::uint64_t run_id, std::uint64_t step, const core::AgentState& state, double compute_time_s,
                        const core::Decision& decision) {
  if (!active_ || run_id != run_id_ || state.id >= agents_) return;
  samples_[state.id][step] = {state, compute_time_s * 1e6, decision};
}

void LiveFeed::AddEvent(std::uint64_t run_id, const core::Event& event) {
  if (active_ && run_id == run_id_) events_.push_back(event);
}

void LiveFeed::StepComplete(std::uint64_t run_id, std::uint64_t step) {
  if (!active_ || run_id != run_id_) return;
  record::SceneStep s;
  s.step = step;
  s.states.reserve(agents_);
  for (std::size_t i = 0; i < agents_; ++i) {
    auto& m = samples_[i];
    // The newest sample at or before `step`: an inactive agent's last one.
    auto it = m.upper_bound(step);
    if (it != m.begin()) {
      last_[i] = std::prev(it)->second;
      has_last_[i] = true;
      m.erase(m.begin(), it);
    }
    if (!has_last_[i]) return;  // an agent never heard of yet: nothing to show
  }
  for (std::size_t i = 0; i < agents_; ++i) {
    s.states.push_back(last_[i].state);
    s.states.back().id = static_cast<std::uint32_t>(i);
    s.decisions.push_back(last_[i].decision);  // of the agent step that led to the state
    s.compute_us.push_back(last_[i].compute_us);
  }
  s.events.swap(events_);
  server_.PublishStep(std::move(s));
}

}  // namespace uavsim::monitor
