// Assembles the per-step pair separations of a run observed from outside:
// ticks (who is active at step k) and state samples arrive separately, late,
// out of order or not at all. Step k is measured once its tick and the
// states of all its active agents are in; steps are emitted in order. A
// step still incomplete `gap_after_s` after a later step (or the run's end)
// is given up and reported as a gap, so one lost sample cannot hold back the
// rest of the run; steps whose tick never came are gaps too.
// Pure: the caller passes the time (seconds on any monotonic clock).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "core/run_tracker.hpp"
#include "core/scenario.hpp"
#include "core/state.hpp"

namespace uavsim::core {

class SeparationAssembler {
 public:
  struct Step {
    std::uint64_t step = 0;
    double time_s = 0.0;
    std::vector<PairSeparation> pairs;
  };
  using Gap = std::pair<std::uint64_t, std::uint64_t>;  // from, to (inclusive)

  explicit SeparationAssembler(double gap_after_s) : gap_after_s_(gap_after_s) {}

  // Steps before `step` were measured elsewhere (a monitor restarted mid-run
  // continues its predecessor's record): not measured, not gaps.
  void StartAt(std::uint64_t step);
  // Until the scenario is known, ticks and states are only kept.
  void SetScenario(const Scenario& scenario);
  bool has_scenario() const { return scenario_.has_value(); }
  void AddTick(std::uint64_t step, std::vector<std::uint32_t> active);
  // States of steps already emitted are ignored.
  void AddState(std::uint64_t step, const AgentState& state);
  // The run is over and its last step is `last_step` (every step up to it
  // has a tick): no later tick will come to give up a blocked step, and
  // nothing is complete before every step up to `last_step` is measured or
  // given up.
  void SetEnded(std::uint64_t last_step) {
    ended_ = true;
    last_step_ = last_step;
  }

  // Emits (through `on_step`) every step now complete and gives up blocked
  // ones (at once if `give_up`; then steps up to the last one whose ticks
  // never came are a gap too). Returns true when nothing is pending: no tick
  // waits and, once the end is known, every step up to the last is done.
  template <typename OnStep>
  bool Poll(double now_s, bool give_up, OnStep&& on_step);

  std::uint64_t next_step() const { return next_step_; }  // every step below is emitted or a gap
  std::size_t pending_ticks() const { return ticks_.size(); }
  const std::vector<Gap>& gaps() const { return gaps_; }

 private:
  // The step of the earliest tick if it can be emitted or given up now.
  enum class Ready { kNo, kComplete, kGiveUp };
  Ready Check(double now_s, bool give_up);
  Step Measure();
  void Skip();
  void AddGap(std::uint64_t from, std::uint64_t to);

  double gap_after_s_;
  std::optional<Scenario> scenario_;
  std::map<std::uint64_t, std::vector<std::uint32_t>> ticks_;
  std::map<std::uint64_t, std::map<std::uint32_t, AgentState>> states_;
  std::uint64_t next_step_ = 0;
  std::optional<std::uint64_t> blocked_step_;
  double blocked_since_s_ = 0.0;
  bool ended_ = false;
  std::optional<std::uint64_t> last_step_;
  std::vector<Gap> gaps_;
};

template <typename OnStep>
bool SeparationAssembler::Poll(double now_s, bool give_up, OnStep&& on_step) {
  if (!scenario_) {
    while (give_up && !ticks_.empty()) Skip();  // never measurable
  } else {
    for (;;) {
      const Ready ready = Check(now_s, give_up);
      if (ready == Ready::kNo) break;
      if (ready == Ready::kComplete) {
        on_step(Measure());
      } else {
        Skip();
      }
    }
  }
  if (give_up && ticks_.empty() && last_step_ && next_step_ <= *last_step_) {
    AddGap(next_step_, *last_step_);  // their ticks never came
    next_step_ = *last_step_ + 1;
  }
  return ticks_.empty() && (!last_step_ || next_step_ > *last_step_);
}

}  // namespace uavsim::core
