// The one rule by which an agent or a monitor decides that the world is
// gone (no DDS here, so it is unit-tested on its own):
//  - the world is the participant that assigned the current run: its GUID
//    prefix is pinned by Pin(); ticks and the shutdown command count only
//    from it (FromWorld), any writer before the first assignment;
//  - in a run, no valid tick for the adaptive deadline (start_timeout_s
//    before the run's first tick: the world's start phase) means the world
//    is lost. The deadline is core::LossDeadline over the intervals between
//    the run's ticks: world_timeout_s while ticks come fast, 20 x the
//    longest of the last 64 intervals on a slow (loaded, large) run, at most
//    120 s; a slow machine is not a dead world, and the world's own wait for
//    a dead agent (10 x its slowest step, at most 60 s) ends first;
//  - once the pinned world's tick writer was seen matched and alive, its
//    liveliness lapsed for longer than start_timeout_s means the world left.
//    A shorter lapse does not: on a loaded machine the world's 1 s
//    liveliness lapses while it lives (its 128 assignments of a 128-agent
//    run took 11 s to send, and agents that took the lapse for a dead world
//    left the run). In a run, the silence rule above decides first;
//  - once the pinned world's participant was seen matched on any of the
//    node's readers (ticks, assignments), it being matched on none any more
//    means the world left, even if its tick writer never matched (a
//    discovery that had not completed when the world ended).
// The node feeds it its readers' view of the pinned prefix (Check).
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "core/loss_deadline.hpp"

namespace uavsim::dds {

class WorldWatchdog {
 public:
  using Clock = std::chrono::steady_clock;
  enum class Verdict {
    kFine,
    kSilent,  // in a run and no tick for limit_s()
    kGone,    // the pinned world's participant left, or its tick writer's liveliness lapsed too long
  };

  WorldWatchdog(double world_timeout_s, double start_timeout_s);

  // The participant that assigned the run (its GUID prefix text).
  void Pin(const std::string& prefix) { pinned_ = prefix; }
  const std::string& pinned() const { return pinned_; }
  // True for samples of the pinned world, and for any source before a world is pinned.
  bool FromWorld(const std::string& source) const { return pinned_.empty() || source == pinned_; }
  // Forgets the world (an agent staying up for the next one, --persist).
  void Forget();

  // A run began at `now` (or its deadline restarts, e.g. when the agent
  // published its state 0): the start timeout applies until a tick comes.
  void RunStarted(Clock::time_point now);
  void RestartTimer(Clock::time_point now) { last_tick_at_ = now; }
  void RunEnded() { in_run_ = false; }
  bool in_run() const { return in_run_; }
  // A valid tick of the pinned world came at `now`.
  void Ticked(Clock::time_point now);
  bool ticked() const { return ticked_; }
  // The silence allowed now: the adaptive deadline once the run ticked, else start_timeout_s.
  double limit_s() const { return ticked_ ? deadline_.deadline_s() : start_timeout_s_; }
  double start_timeout_s() const { return start_timeout_s_; }

  // `world_matched`: one of the node's readers (ticks, assignments) is
  // matched with the pinned prefix (false when nothing is pinned);
  // `alive_writers`: the tick reader's live writers.
  Verdict Check(Clock::time_point now, bool world_matched, int alive_writers);

 private:
  double world_timeout_s_;
  double start_timeout_s_;
  core::LossDeadline deadline_;
  std::string pinned_;
  bool in_run_ = false;
  bool ticked_ = false;
  bool seen_alive_ = false;
  bool seen_matched_ = false;
  std::optional<Clock::time_point> lapsed_at_;  // seen alive, not alive since then
  Clock::time_point last_tick_at_{};
};

}  // namespace uavsim::dds
