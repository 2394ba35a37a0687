// dds/world_watchdog: the one rule by which an agent or a monitor decides
// the world is gone (pinned prefix, silence in a run, writer gone).
#include "dds/world_watchdog.hpp"

#include <gtest/gtest.h>

namespace uavsim::dds {
namespace {

using Verdict = WorldWatchdog::Verdict;
using Clock = WorldWatchdog::Clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

const Clock::time_point t0 = Clock::time_point() + std::chrono::hours(1);

TEST(WorldWatchdog, BeforeAnAssignmentAnySourceIsTheWorldAndNothingIsLost) {
  WorldWatchdog w(3.0, 12.0);
  EXPECT_TRUE(w.FromWorld("aa"));
  EXPECT_TRUE(w.FromWorld("bb"));
  // Not pinned: a tick writer coming and going (a rogue, another run's world) is not "the world".
  EXPECT_EQ(w.Check(t0, true, 1), Verdict::kFine);
  EXPECT_EQ(w.Check(t0 + milliseconds(100), false, 0), Verdict::kFine);
  EXPECT_EQ(w.Check(t0 + std::chrono::hours(1), false, 0), Verdict::kFine) << "no run: no silence deadline";
}

TEST(WorldWatchdog, PinnedWorldOnly) {
  WorldWatchdog w(3.0, 12.0);
  w.Pin("aa");
  EXPECT_TRUE(w.FromWorld("aa"));
  EXPECT_FALSE(w.FromWorld("bb"));
  w.Forget();
  EXPECT_TRUE(w.FromWorld("bb"));
  EXPECT_EQ(w.pinned(), "");
}

TEST(WorldWatchdog, StartTimeoutUntilTheFirstTickThenWorldTimeout) {
  WorldWatchdog w(3.0, 12.0);
  w.Pin("aa");
  w.RunStarted(t0);
  EXPECT_DOUBLE_EQ(w.limit_s(), 12.0);
  EXPECT_EQ(w.Check(t0 + milliseconds(11900), true, 1), Verdict::kFine);
  EXPECT_EQ(w.Check(t0 + milliseconds(12100), true, 1), Verdict::kSilent);
  w.Ticked(t0 + milliseconds(12100));
  EXPECT_DOUBLE_EQ(w.limit_s(), 3.0);
  EXPECT_EQ(w.Check(t0 + milliseconds(15000), true, 1), Verdict::kFine);
  EXPECT_EQ(w.Check(t0 + milliseconds(15200), true, 1), Verdict::kSilent);
  // A restarted timer (the agent published its state 0) keeps the limit.
  w.RestartTimer(t0 + milliseconds(15200));
  EXPECT_EQ(w.Check(t0 + milliseconds(18000), true, 1), Verdict::kFine);
  w.RunEnded();
  EXPECT_EQ(w.Check(t0 + std::chrono::hours(2), true, 1), Verdict::kFine) << "between runs: no deadline";
  w.RunStarted(t0 + std::chrono::hours(2));
  EXPECT_DOUBLE_EQ(w.limit_s(), 12.0) << "a new run starts with the start timeout";
}

TEST(WorldWatchdog, ASlowRunStretchesTheDeadlineAFastOneKeepsTheTimeout) {
  WorldWatchdog w(3.0, 12.0);
  w.Pin("aa");
  w.RunStarted(t0);
  auto t = t0;
  for (int i = 0; i < 100; ++i) w.Ticked(t += milliseconds(2));  // 500 ticks/s
  EXPECT_DOUBLE_EQ(w.limit_s(), 3.0);
  EXPECT_EQ(w.Check(t + milliseconds(3100), true, 1), Verdict::kSilent);
  w.Ticked(t += milliseconds(1200));  // a loaded machine: 1.2 s between two ticks
  // Twice the world's 10 x: the world itself may wait 12 s for a dead agent.
  EXPECT_DOUBLE_EQ(w.limit_s(), 24.0);
  EXPECT_EQ(w.Check(t + milliseconds(12100), true, 1), Verdict::kFine) << "the world's own loss deadline, not dead";
  EXPECT_EQ(w.Check(t + milliseconds(23000), true, 1), Verdict::kFine) << "slow, not dead";
  EXPECT_EQ(w.Check(t + milliseconds(24100), true, 1), Verdict::kSilent);
  w.Ticked(t += seconds(30));
  EXPECT_DOUBLE_EQ(w.limit_s(), 120.0) << "bounded (twice the world's 60 s)";
  w.RunEnded();
  w.RunStarted(t);
  w.Ticked(t += milliseconds(2));
  EXPECT_DOUBLE_EQ(w.limit_s(), 3.0) << "a new run forgets the last one's slowness";
}

TEST(WorldWatchdog, ThePinnedWritersLapseIsLostOnlyOnceItWasSeenAliveAndOnlyWhenLong) {
  WorldWatchdog w(3.0, 12.0);
  w.Pin("aa");
  EXPECT_EQ(w.Check(t0, false, 0), Verdict::kFine) << "not matched yet";
  EXPECT_EQ(w.Check(t0, true, 0), Verdict::kFine) << "matched, liveliness not asserted yet";
  EXPECT_EQ(w.Check(t0, true, 1), Verdict::kFine);
  EXPECT_EQ(w.Check(t0, true, 0), Verdict::kFine) << "liveliness lapsed: a loaded world, not yet a dead one";
  EXPECT_EQ(w.Check(t0 + seconds(12), true, 0), Verdict::kFine) << "lapsed for the start timeout, not more";
  EXPECT_EQ(w.Check(t0 + seconds(13), true, 0), Verdict::kGone) << "lapsed for longer than the start timeout";
  WorldWatchdog v(3.0, 12.0);
  v.Pin("aa");
  EXPECT_EQ(v.Check(t0, true, 1), Verdict::kFine);
  EXPECT_EQ(v.Check(t0 + seconds(1), true, 0), Verdict::kFine) << "lapsed";
  EXPECT_EQ(v.Check(t0 + seconds(10), true, 1), Verdict::kFine) << "alive again";
  EXPECT_EQ(v.Check(t0 + seconds(20), true, 0), Verdict::kFine) << "a new lapse counts from its own start";
  EXPECT_EQ(v.Check(t0 + seconds(33), true, 0), Verdict::kGone);
  WorldWatchdog u(3.0, 12.0);
  u.Pin("aa");
  EXPECT_EQ(u.Check(t0, true, 2), Verdict::kFine);
  EXPECT_EQ(u.Check(t0, false, 1), Verdict::kGone) << "unmatched (another writer alive does not count)";
}

TEST(WorldWatchdog, TheWorldsParticipantLeavingIsLostEvenIfItsTickWriterNeverMatched) {
  // A restarted monitor matched the world's assignment writer, not yet its
  // tick writer (no liveliness seen), when the world ended.
  WorldWatchdog w(3.0, 12.0);
  w.Pin("aa");
  EXPECT_EQ(w.Check(t0, false, 0), Verdict::kFine) << "never matched: nothing to lose";
  EXPECT_EQ(w.Check(t0, true, 0), Verdict::kFine) << "matched through the assignments only";
  EXPECT_EQ(w.Check(t0, true, 0), Verdict::kFine) << "no liveliness was ever seen: not lost for that";
  EXPECT_EQ(w.Check(t0, false, 0), Verdict::kGone) << "matched on no reader any more: the participant left";
}

TEST(WorldWatchdog, ForgettingTheWorldForgetsThatItWasSeen) {
  WorldWatchdog w(3.0, 12.0);
  w.Pin("aa");
  EXPECT_EQ(w.Check(t0, true, 1), Verdict::kFine);
  EXPECT_EQ(w.Check(t0, false, 0), Verdict::kGone);
  w.Forget();  // --persist: wait for the next world
  EXPECT_EQ(w.Check(t0, false, 0), Verdict::kFine);
  w.Pin("bb");
  EXPECT_EQ(w.Check(t0, false, 0), Verdict::kFine) << "the new world was not seen yet";
}

}  // namespace
}  // namespace uavsim::dds
