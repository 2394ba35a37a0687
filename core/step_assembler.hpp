// Assembles the steps of a run observed from outside (the monitor) from the
// agents' state samples, which arrive separately, late, out of order or not
// at all. The one place where "step k is complete", "step k is a gap" and
// "agent i is lost" are decided for a recorded run.
//
// Step 0 is the initial states (core::InitialStates: what every agent must
// start from, bit for bit). Step k+1 is step k with the state k+1 of each
// agent active at k; agents not active at k (arrived, lost) are carried
// unchanged, and an agent declared lost at k or before (AddLost, from the
// world's `lost` event) is carried with status lost, as core::Lockstep does.
// The active set comes from the states, not from the world's ticks (a tick is
// not resent to a reader matched late; the agents' states are). A step is
// emitted once all its states are in; steps are emitted in order, and
// nothing is emitted after a step where no agent is active.
//
// Nothing is given up by time here: a missing sample holds the later steps
// until it comes or the caller gives up (Poll with give_up, once the run's
// end is known and overdue). Giving up emits every later step whose states
// all came (assembled on the last emitted step) and reports the holes and
// the steps up to the end as gaps.
// Pure: no clock, no I/O.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "core/agent_controller.hpp"
#include "core/run_tracker.hpp"
#include "core/scenario.hpp"
#include "core/simulator.hpp"
#include "core/state.hpp"

namespace uavsim::core {

class StepAssembler {
 public:
  // One agent's state sample of a step, with what the agent measured and
  // decided in the step that led to it.
  struct Sample {
    AgentState state;
    double compute_time_s = 0.0;
    Decision decision;
  };
  // An assembled step: every agent's state (id order), the agents'
  // decisions and compute times (microseconds; empty decisions and zero
  // times at step 0), and the separations of the pairs active at the step.
  struct Step {
    StepRecord record;
    double time_s = 0.0;
    std::vector<PairSeparation> separations;
  };
  using Gap = std::pair<std::uint64_t, std::uint64_t>;  // from, to (inclusive)

  // A run from its start: the first Poll emits step 0 = `initial`.
  StepAssembler(const Scenario& scenario, std::vector<AgentState> initial);
  // A run continued after `last_step`, whose states `last_states` were
  // recorded elsewhere (a monitor restarted mid-run): not emitted again.
  StepAssembler(const Scenario& scenario, std::uint64_t last_step, std::vector<AgentState> last_states);

  // A sample of an agent's state at `step` (>= 1). Returns false (and keeps
  // nothing) for a step already emitted or given up.
  bool AddState(std::uint64_t step, Sample sample);
  // The world declared `agent` lost at `step`.
  void AddLost(std::uint32_t agent, std::uint64_t step);
  // The run's last step is `last_step` (the outcome's step count).
  void SetEnd(std::uint64_t last_step);

  // Emits (through `on_step(const Step&)`) every step now complete. With
  // `give_up` and the end known, also every later step whose states all came,
  // then reports the rest up to the end as a gap. Gaps are reported through
  // `on_gap(const Gap&, bool trailing)`: trailing = no step follows it (the
  // steps up to the end that never came). Returns done().
  template <typename OnStep, typename OnGap>
  bool Poll(bool give_up, OnStep&& on_step, OnGap&& on_gap);

  // The end is known and every step up to it is emitted or a gap.
  bool done() const { return end_ && next_step_ > *end_; }
  std::uint64_t next_step() const { return next_step_; }
  std::optional<std::uint64_t> end() const { return end_; }
  // Every agent's state at next_step() - 1 (the last step emitted).
  const std::vector<AgentState>& current() const { return current_; }
  const std::vector<Gap>& gaps() const { return gaps_; }

 private:
  // Step `step` assembled on current_; nothing if an active agent's sample is missing.
  std::optional<Step> Assemble(std::uint64_t step) const;
  void Emitted(const Step& s);
  void AddGap(std::uint64_t from, std::uint64_t to);
  bool AnyActive() const;

  Scenario scenario_;
  std::vector<AgentState> current_;
  std::uint64_t next_step_ = 0;
  std::optional<Step> initial_;  // step 0, until emitted
  std::map<std::uint64_t, std::map<std::uint32_t, Sample>> samples_;
  std::map<std::uint32_t, std::uint64_t> lost_;  // agent -> step it was declared lost at
  std::optional<std::uint64_t> end_;
  std::vector<Gap> gaps_;
};

template <typename OnStep, typename OnGap>
bool StepAssembler::Poll(bool give_up, OnStep&& on_step, OnGap&& on_gap) {
  if (initial_) {
    const Step s = std::move(*initial_);
    initial_.reset();
    Emitted(s);
    on_step(s);
  }
  while (!done() && AnyActive()) {
    std::optional<Step> s = Assemble(next_step_);
    if (!s) break;
    Emitted(*s);
    on_step(*s);
  }
  if (give_up && end_ && !done()) {
    std::vector<std::uint64_t> later;
    for (const auto& kv : samples_) {
      if (kv.first >= next_step_ && kv.first <= *end_) later.push_back(kv.first);
    }
    for (std::uint64_t k : later) {
      if (k < next_step_) continue;
      std::optional<Step> s = Assemble(k);
      if (!s) continue;
      if (k > next_step_) {
        AddGap(next_step_, k - 1);
        on_gap(Gap(next_step_, k - 1), false);
      }
      Emitted(*s);
      on_step(*s);
    }
    if (next_step_ <= *end_) {
      AddGap(next_step_, *end_);
      on_gap(Gap(next_step_, *end_), true);
      next_step_ = *end_ + 1;
    }
    samples_.clear();
  }
  return done();
}

}  // namespace uavsim::core
