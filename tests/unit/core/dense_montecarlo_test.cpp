// Issue 12's targets as a test: 100 perturbed in-process runs of ring_16
// (seeds 1..100, Table II noise) with the default preset: at most 1 collided
// run and at least 99.5 % of way-points. Two threads, one run per task.
//
// DISABLED: the targets are not met yet (measured on these seeds: default
// "interval" 8/100 collided runs, 1466/1600 way-points; the free-heading
// preset 95/100 collided). Run it with --gtest_also_run_disabled_tests; enable
// it in the commit that makes the default meet the targets.
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"

namespace uavsim::core {
namespace {

TEST(DenseMonteCarlo, DISABLED_Ring16DefaultPresetMeetsTheTargets) {
  const Scenario s = loader::LoadScenarioFile(std::string(UAVSIM_SOURCE_DIR) + "/config/scenarios/ring_16.yaml");
  ASSERT_EQ(s.agents.size(), 16u);
  // The scenario file must use the default preset, or this tests something else.
  const AlgorithmConfig def = *PresetConfig("interval");
  ASSERT_EQ(s.algorithm.avoidance.resolution, def.avoidance.resolution);
  ASSERT_EQ(s.algorithm.control.capture, def.control.capture);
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
  int collided = 0;
  std::uint64_t reached = 0, total = 0;
  for (const Outcome& r : outcomes) {
    collided += r.Collided() ? 1 : 0;
    reached += r.waypoints_reached;
    total += r.waypoints_total;
  }
  ASSERT_EQ(total, 1600u);
  EXPECT_LE(collided, 1) << collided << " collided runs of 100";
  EXPECT_GE(static_cast<double>(reached), 0.995 * total) << reached << "/" << total << " way-points";
}

}  // namespace
}  // namespace uavsim::core
