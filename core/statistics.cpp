#include "core/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavsim::core {

Proportion Wilson(std::uint64_t k, std::uint64_t n, double z) {
  Proportion p;
  p.successes = k;
  p.trials = n;
  if (n == 0) {
    p.lo = 0.0;
    p.hi = 1.0;
    return p;
  }
  const double nn = static_cast<double>(n);
  const double phat = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double centre = (phat + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(phat * (1 - phat) / nn + z2 / (4 * nn * nn));
  p.rate = phat;
  p.lo = std::max(0.0, centre - half);
  p.hi = std::min(1.0, centre + half);
  return p;
}

RunSummary Summarize(const Outcome& o, std::vector<double> compute_us) {
  RunSummary r;
  r.seed = o.seed;
  r.agents = static_cast<std::uint32_t>(o.agents.size());
  r.collisions = o.collisions;
  for (const AgentOutcome& a : o.agents) r.agents_in_collision += a.collisions > 0 ? 1 : 0;
  r.waypoints_reached = o.waypoints_reached;
  r.waypoints_total = o.waypoints_total;
  r.min_clearance_m = std::numeric_limits<double>::infinity();
  for (const PairSeparation& p : o.pairs) r.min_clearance_m = std::min(r.min_clearance_m, p.min_clearance_m);
  r.state_hash = o.state_hash;
  r.compute_us = std::move(compute_us);
  return r;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
}

MonteCarloStats Aggregate(const std::vector<RunSummary>& runs) {
  MonteCarloStats s;
  s.runs = runs.size();
  std::uint64_t collided = 0, agent_hits = 0, agent_total = 0, wp = 0, wp_total = 0;
  std::vector<double> clearances, compute;
  double compute_sum = 0.0;
  for (const RunSummary& r : runs) {
    collided += r.collisions > 0 ? 1 : 0;
    agent_hits += r.agents_in_collision;
    agent_total += r.agents;
    wp += r.waypoints_reached;
    wp_total += r.waypoints_total;
    clearances.push_back(r.min_clearance_m);
    for (double c : r.compute_us) compute_sum += c;
    compute.insert(compute.end(), r.compute_us.begin(), r.compute_us.end());
  }
  s.collided_runs = Wilson(collided, s.runs);
  s.agents_collided = Wilson(agent_hits, agent_total);
  s.waypoints = Wilson(wp, wp_total);
  if (!clearances.empty()) {
    s.min_clearance_min_m = *std::min_element(clearances.begin(), clearances.end());
    s.min_clearance_median_m = Quantile(clearances, 0.5);
  }
  if (!compute.empty()) {
    s.compute_mean_us = compute_sum / static_cast<double>(compute.size());
    s.compute_p99_us = Quantile(std::move(compute), 0.99);
  }
  return s;
}

}  // namespace uavsim::core
