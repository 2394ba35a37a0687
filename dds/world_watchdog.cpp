#include "dds/world_watchdog.hpp"

namespace uavsim::dds {

void WorldWatchdog::Forget() {
  pinned_.clear();
  seen_alive_ = false;
}

void WorldWatchdog::RunStarted(Clock::time_point now) {
  in_run_ = true;
  ticked_ = false;
  last_tick_at_ = now;
}

void WorldWatchdog::Ticked(Clock::time_point now) {
  ticked_ = true;
  last_tick_at_ = now;
}

WorldWatchdog::Verdict WorldWatchdog::Check(Clock::time_point now, bool world_matched, int alive_writers) {
  world_matched = world_matched && !pinned_.empty();
  if (world_matched && alive_writers > 0) seen_alive_ = true;
  if (in_run_ && now - last_tick_at_ > std::chrono::duration<double>(limit_s())) return Verdict::kSilent;
  if (seen_alive_ && (!world_matched || alive_writers == 0)) return Verdict::kGone;
  return Verdict::kFine;
}

}  // namespace uavsim::dds
