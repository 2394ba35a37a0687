// The in-process reference simulator: every agent's AgentController stepped
// in lockstep in one process, refereed by a RunTracker. The distributed
// processes follow exactly this protocol (ARCHITECTURE.md §2), so their state
// hash must equal RunResult::outcome.state_hash for the same seed.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/agent_controller.hpp"
#include "core/run_tracker.hpp"
#include "core/scenario.hpp"

namespace uavsim::core {

struct RunOptions {
  bool keep_states = true;      // keep per-step states in the result
  bool keep_decisions = false;  // keep per-step decisions in the result
  bool perturb = false;         // apply the scenario's Monte-Carlo perturbation
  // Optional clock injected by the caller (core reads no clock itself): if
  // set, each agent step is timed with it and StepRecord::compute_us filled.
  std::function<double()> now_us;
};

struct StepRecord {
  std::uint64_t step = 0;
  std::vector<AgentState> states;   // every agent, id order
  std::vector<Decision> decisions;  // per agent (empty if not kept / inactive)
  std::vector<double> compute_us;   // per agent time of the step k-1 -> k (0 if inactive or untimed)
};

struct RunResult {
  Outcome outcome;
  std::vector<StepRecord> steps;  // step 0 .. outcome.steps, if kept
  std::vector<Event> events;
};

// The lockstep protocol of a run, without the agents: which agents step at
// k, how the states of step k+1 are completed, refereeing and the end rule.
// RunInProcess drives it with AgentControllers in one process; the world
// process drives it with states received over DDS. Step k -> k+1:
//   1. Active(k): the agents active at k must each produce their state k+1
//      (from their own state k and the states at k of the others active).
//   2. Complete(next): agents not active at k carry their state unchanged;
//      the tracker checks the segment k -> k+1 and hashes states k+1.
//   3. The run ends when no agent is active or the step limit is reached.
class Lockstep {
 public:
  Lockstep(const Scenario& scenario, std::uint64_t seed, std::vector<AgentState> initial);

  std::uint64_t step() const { return k_; }
  double time_s() const;
  bool finished() const { return finished_; }
  const std::vector<AgentState>& states() const { return states_; }
  // Ids of the agents that must step from k to k+1.
  std::vector<std::uint32_t> Active() const;

  // `next` holds the state k+1 of every agent in Active() (any order).
  // Throws std::invalid_argument if one is missing or unexpected. Returns the
  // events of the step.
  std::vector<Event> Complete(const std::vector<AgentState>& next);

  // Declares an agent lost at the current step: it stops being active.
  Event MarkLost(std::uint32_t agent);

  // Ends the run early (e.g. aborted by the user).
  void Abort() {
    finished_ = true;
    aborted_ = true;
  }

  Outcome Finish() const;

 private:
  const Scenario& scenario_;
  std::uint64_t k_ = 0;
  std::vector<AgentState> states_;
  RunTracker tracker_;
  bool finished_ = false;
  bool aborted_ = false;
  void UpdateFinished();
};

// Runs `scenario` with `seed` to its end: every agent arrived, or the time
// limit. `on_step` (optional) sees each step record as it is produced.
RunResult RunInProcess(const Scenario& scenario, std::uint64_t seed, const RunOptions& options = {},
                       const std::function<void(const StepRecord&)>& on_step = {});

// The initial states of a run: perturbed with a generator derived from the
// seed if options.perturb, else exactly the scenario's.
std::vector<AgentState> InitialStates(const Scenario& scenario, std::uint64_t seed, bool perturb);

// The observations agent `self` makes at step k: every other agent active at
// step k with its radius.
std::vector<Observed> ObservationsFor(const Scenario& scenario, const std::vector<AgentState>& at_k,
                                      std::uint32_t self);

}  // namespace uavsim::core
