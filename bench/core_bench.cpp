// Google Benchmark of the core: one agent step (sense + estimate + avoid +
// control + integrate) with 1, 2, 5, 10 and 50 obstacles in sensor range,
// with the default preset, "interval-v4" (the default before the box cones:
// the cones from the boxes' circumscribed spheres) and "interval-greedy"
// (the default before issue 12) side by side, and one whole S3 run
// in-process.
//   build/bench/core_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <cmath>
#include <string>

#include <benchmark/benchmark.h>

#include "core/dynamics.hpp"
#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"

namespace {

using namespace uavsim::core;
constexpr double kPi = 3.14159265358979323846;

// The observer flies east from the origin; n obstacles start on a 200 m
// circle ahead of it and converge on points near its path, so every one is
// tracked and most are threats. Every 40 steps the encounter starts again.
// `preset`: the configuration (the default, or "interval-greedy", the
// default before issue 12, for a before/after comparison in one sitting).
void AgentStep(benchmark::State& state, const AlgorithmConfig& algorithm) {
  const int n = static_cast<int>(state.range(0));
  AgentSpec spec;
  spec.name = "own";
  spec.waypoints_enu_m = {Eigen::Vector3d(5000, 0, 0)};
  AgentController ctl(0, spec, algorithm, 0.25, 2.0, 1);
  AgentState own;
  own.attitude_rad = Eigen::Vector3d(0, 0, 0);
  own.velocity_enu_mps = Eigen::Vector3d(18, 0, 0);

  std::vector<Eigen::Vector3d> p0(n), v(n);
  for (int i = 0; i < n; ++i) {
    const double a = -kPi / 2 + kPi * (i + 0.5) / n;
    p0[i] = Eigen::Vector3d(200 * std::cos(a) + 100, 200 * std::sin(a), 3.0 * (i % 5 - 2));
    const Eigen::Vector3d meet(100 + 10.0 * (i % 7), 2.0 * (i % 3 - 1), 0);
    v[i] = 18.0 * (meet - p0[i]).normalized();
  }
  std::vector<Observed> others(n);
  std::int64_t k = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(k % 40) * 0.25;
    own.position_enu_m = Eigen::Vector3d(18.0 * t, 0, 0);
    for (int i = 0; i < n; ++i) {
      others[i].state.id = static_cast<std::uint32_t>(i + 1);
      others[i].state.position_enu_m = p0[i] + v[i] * t;
      others[i].state.velocity_enu_mps = v[i];
      others[i].radius_m = 2.5;
    }
    StepOutput out = ctl.Step(own, others);
    benchmark::DoNotOptimize(out);
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_AgentStep(benchmark::State& state) { AgentStep(state, AlgorithmConfig{}); }
void BM_AgentStepSphereCones(benchmark::State& state) { AgentStep(state, *PresetConfig("interval-v4")); }
void BM_AgentStepGreedy(benchmark::State& state) { AgentStep(state, *PresetConfig("interval-greedy")); }
BENCHMARK(BM_AgentStep)->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AgentStepSphereCones)->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AgentStepGreedy)->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);

void BM_S3RunInProcess(benchmark::State& state) {
  const Scenario s =
      uavsim::loader::LoadScenarioFile(std::string(UAVSIM_SOURCE_DIR) + "/config/scenarios/s3_concentric.yaml");
  RunOptions o;
  o.keep_states = false;
  std::uint64_t seed = 1;
  std::uint64_t steps = 0;
  for (auto _ : state) {
    const RunResult r = RunInProcess(s, seed++, o);
    steps += r.outcome.steps;
    benchmark::DoNotOptimize(r.outcome.state_hash);
  }
  state.counters["steps_per_run"] = benchmark::Counter(static_cast<double>(steps) / state.iterations());
}
BENCHMARK(BM_S3RunInProcess)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
