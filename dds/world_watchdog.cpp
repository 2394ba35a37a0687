#include "dds/world_watchdog.hpp"

#include <algorithm>

namespace uavsim::dds {

namespace {
// Twice the world's own rule (10 x its slowest recent step, at most 60 s,
// over the same intervals): while the world waits that long for a dead
// agent's state it sends no tick, and a watchdog with the same rule raced it
// (swarm_dds_kill_under_load: 19 of 64 agents left when the world stayed
// silent for its 3.48 s deadline).
core::LossDeadlineConfig TickDeadline(double world_timeout_s) {
  core::LossDeadlineConfig c;
  c.floor_s = world_timeout_s;
  c.factor = 20.0;
  c.ceiling_s = std::max(120.0, world_timeout_s);
  c.window_steps = 64;
  return c;
}
}  // namespace

WorldWatchdog::WorldWatchdog(double world_timeout_s, double start_timeout_s)
    : world_timeout_s_(world_timeout_s), start_timeout_s_(start_timeout_s), deadline_(TickDeadline(world_timeout_s)) {}

void WorldWatchdog::Forget() {
  pinned_.clear();
  seen_alive_ = false;
  seen_matched_ = false;
  lapsed_at_.reset();
}

void WorldWatchdog::RunStarted(Clock::time_point now) {
  in_run_ = true;
  ticked_ = false;
  last_tick_at_ = now;
  deadline_ = core::LossDeadline(TickDeadline(world_timeout_s_));
}

void WorldWatchdog::Ticked(Clock::time_point now) {
  if (ticked_ && now > last_tick_at_) deadline_.Observe(std::chrono::duration<double>(now - last_tick_at_).count());
  ticked_ = true;
  last_tick_at_ = now;
}

WorldWatchdog::Verdict WorldWatchdog::Check(Clock::time_point now, bool world_matched, int alive_writers) {
  world_matched = world_matched && !pinned_.empty();
  if (world_matched) seen_matched_ = true;
  if (world_matched && alive_writers > 0) seen_alive_ = true;
  if (in_run_ && now - last_tick_at_ > std::chrono::duration<double>(limit_s())) return Verdict::kSilent;
  if (seen_matched_ && !world_matched) return Verdict::kGone;  // its participant left
  if (!seen_alive_ || alive_writers > 0) {
    lapsed_at_.reset();
    return Verdict::kFine;
  }
  if (!lapsed_at_) lapsed_at_ = now;
  // its tick writer's liveliness lost, for longer than a loaded world's lapse
  if (now - *lapsed_at_ > std::chrono::duration<double>(start_timeout_s_)) return Verdict::kGone;
  return Verdict::kFine;
}

}  // namespace uavsim::dds
