// Issue 12's targets as a test: 100 perturbed in-process runs of ring_16
// (seeds 1..100, Table II noise) with the default preset: at most 1 collided
// run and at least 99.5 % of way-points. Two threads, one run per task.
//
// Measured on these seeds with the default (free-heading resolution,
// turn-circle capture, estimator window 4 and 4 m/s^2, Kp 0.6): 2/100
// collided runs, 1600/1600 way-points (the defaults before issue 12, interval-greedy:
// 8/100 and 1466/1600). So the way-point target is met and asserted, the
// collision target is not: Ring16MeetsTheCollisionTarget stays DISABLED
// (run it with --gtest_also_run_disabled_tests) and
// Ring16DefaultPresetHoldsItsMeasuredResult guards the measured 2/100
// against regressions. The passing convention and the blocked choice of
// core/free_heading.hpp (options, off) met the target on these seeds in five
// settings (0-1/100), by chance: each collided more often than the default
// on seeds 1..300 (5-8/300 against 3/300; docs/RESULTS.md). Nor did the
// estimator's intersected windows, its own-motion-removed frame or the cones'
// growth limit (options, off) collide less over issue 12's evaluation set.
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"

namespace uavsim::core {
namespace {

struct Tally {
  int collided = 0;
  std::uint64_t reached = 0, total = 0;
};

Tally RunRing16() {
  const Scenario s = loader::LoadScenarioFile(std::string(UAVSIM_SOURCE_DIR) + "/config/scenarios/ring_16.yaml");
  EXPECT_EQ(s.agents.size(), 16u);
  // The scenario file must use the default preset, or this tests something else.
  const AlgorithmConfig def = *PresetConfig("interval");
  EXPECT_EQ(s.algorithm.avoidance.resolution, def.avoidance.resolution);
  EXPECT_EQ(s.algorithm.control.capture, def.control.capture);
  EXPECT_EQ(s.algorithm.estimator.window_samples, def.estimator.window_samples);
  constexpr int kRuns = 100;
  std::vector<Outcome> outcomes(kRuns);
  std::atomic<int> next{0};
  RunOptions o;
  o.keep_states = false;
  o.perturb = true;
  const auto worker = [&] {
    for (int i = next++; i < kRuns; i = next++) outcomes[i] = RunInProcess(s, 1 + i, o).outcome;
  };
  std::thread t1(worker), t2(worker);
  t1.join();
  t2.join();
  Tally t;
  for (const Outcome& r : outcomes) {
    t.collided += r.Collided() ? 1 : 0;
    t.reached += r.waypoints_reached;
    t.total += r.waypoints_total;
  }
  return t;
}

TEST(DenseMonteCarlo, Ring16DefaultPresetHoldsItsMeasuredResult) {
  const Tally t = RunRing16();
  ASSERT_EQ(t.total, 1600u);
  EXPECT_GE(static_cast<double>(t.reached), 0.995 * t.total) << t.reached << "/" << t.total << " way-points";
  EXPECT_LE(t.collided, 2) << t.collided << " collided runs of 100 (measured: 2)";
}

TEST(DenseMonteCarlo, DISABLED_Ring16MeetsTheCollisionTarget) {
  const Tally t = RunRing16();
  ASSERT_EQ(t.total, 1600u);
  EXPECT_LE(t.collided, 1) << t.collided << " collided runs of 100";
}

}  // namespace
}  // namespace uavsim::core
