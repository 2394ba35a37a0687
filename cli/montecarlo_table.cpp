#include "cli/montecarlo_table.hpp"

#include <cstdio>
#include <sstream>

namespace uavsim::cli {
namespace {

std::string Rate(const core::Proportion& p) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%llu/%llu (%.1f %%, CI %.1f–%.1f)", static_cast<unsigned long long>(p.successes),
                static_cast<unsigned long long>(p.trials), 100 * p.rate, 100 * p.lo, 100 * p.hi);
  return buf;
}

}  // namespace

std::string FormatMarkdownTable(const std::vector<TableRow>& rows) {
  std::ostringstream os;
  os << "| scenario | mode | runs | collided runs | agents in a collision | way-points attained | "
        "min clearance min / median (m) | compute per agent step mean / p99 (µs) |\n";
  os << "|---|---|---|---|---|---|---|---|\n";
  char buf[128];
  for (const TableRow& r : rows) {
    const core::MonteCarloStats& s = r.stats;
    os << "| " << r.scenario << " | " << r.mode << " | " << s.runs << " | " << Rate(s.collided_runs) << " | "
       << Rate(s.agents_collided) << " | " << Rate(s.waypoints) << " | ";
    std::snprintf(buf, sizeof buf, "%.2f / %.2f | %.1f / %.1f |\n", s.min_clearance_min_m, s.min_clearance_median_m,
                  s.compute_mean_us, s.compute_p99_us);
    os << buf;
  }
  return os.str();
}

}  // namespace uavsim::cli
