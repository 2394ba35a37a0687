// Monte-Carlo statistics (ALGORITHM.md §9): per-run summaries aggregated
// into the Table V quantities, with 95 % Wilson score intervals on rates.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/run_tracker.hpp"

namespace uavsim::core {

struct Proportion {
  std::uint64_t successes = 0;
  std::uint64_t trials = 0;
  double rate = 0.0;
  double lo = 0.0;  // 95 % Wilson score interval
  double hi = 0.0;
};

// Wilson score interval for k successes in n trials at z (1.96 = 95 %).
// n = 0 gives rate 0 and the interval [0, 1].
Proportion Wilson(std::uint64_t k, std::uint64_t n, double z = 1.959963984540054);

// What one run contributes.
struct RunSummary {
  std::uint64_t seed = 0;
  std::uint32_t agents = 0;
  std::uint32_t collisions = 0;           // collision events
  std::uint32_t agents_in_collision = 0;  // agents with at least one collision
  std::uint32_t waypoints_reached = 0;
  std::uint32_t waypoints_total = 0;
  double min_clearance_m = 0.0;  // over all pairs
  std::uint64_t state_hash = 0;
  std::vector<double> compute_us;  // every agent step's compute time
};

RunSummary Summarize(const Outcome& outcome, std::vector<double> compute_us);

struct MonteCarloStats {
  std::uint64_t runs = 0;
  Proportion collided_runs;
  Proportion agents_collided;  // agents with a collision / (runs x agents)
  Proportion waypoints;
  double min_clearance_min_m = 0.0;
  double min_clearance_median_m = 0.0;
  double compute_mean_us = 0.0;
  double compute_p99_us = 0.0;
};

MonteCarloStats Aggregate(const std::vector<RunSummary>& runs);

// The q-quantile (0..1) of `v` by linear interpolation; 0 for an empty set.
double Quantile(std::vector<double> v, double q);

}  // namespace uavsim::core
