#include "cli/summary.hpp"

#include <cstdio>
#include <sstream>

#include "core/hex.hpp"
#include "core/world_report.hpp"

namespace uavsim::cli {

std::string HashHex(std::uint64_t hash) { return core::Hex16(hash); }

std::string FormatOutcomeDetails(const core::Scenario& scenario, const core::Outcome& o) {
  std::ostringstream os;
  char line[256];
  std::snprintf(line, sizeof line, "scenario %s, seed %llu, %zu agents\n", o.scenario.c_str(),
                static_cast<unsigned long long>(o.seed), scenario.agents.size());
  os << line;
  std::snprintf(line, sizeof line, "duration %.2f s (%llu steps of %.3g s), end: %s\n", o.duration_s,
                static_cast<unsigned long long>(o.steps), scenario.dt_s, core::ToString(o.end_reason));
  os << line;
  os << "collisions: " << o.collisions << "\n";
  for (const core::PairSeparation& p : o.pairs) {
    std::snprintf(line, sizeof line, "  %s-%s: min clearance %.2f m (centre distance %.2f m) at t=%.2f s%s\n",
                  scenario.agents[p.agent_a].name.c_str(), scenario.agents[p.agent_b].name.c_str(), p.min_clearance_m,
                  p.min_distance_m, p.time_s,
                  p.collisions ? (" COLLIDED x" + std::to_string(p.collisions)).c_str() : "");
    os << line;
  }
  os << "way-points: " << o.waypoints_reached << "/" << o.waypoints_total << "\n";
  for (const core::AgentOutcome& a : o.agents) {
    os << "  " << a.name << ": " << a.waypoints_reached << "/" << a.waypoints_total;
    if (!a.waypoint_times_s.empty()) {
      os << " at";
      for (double t : a.waypoint_times_s) {
        std::snprintf(line, sizeof line, " %.2f s", t);
        os << line;
      }
    }
    os << " (" << core::ToString(a.final_status) << ")\n";
  }
  return os.str();
}

std::string FormatInProcessOutcome(const core::Scenario& scenario, const core::Outcome& outcome, double wall_s) {
  std::uint32_t lost = 0;
  for (const core::AgentOutcome& a : outcome.agents) lost += a.final_status == core::AgentStatus::kLost ? 1 : 0;
  const core::WorldOutcomeReport report = core::OutcomeReportOf(outcome, 0, lost, wall_s, 0);
  return FormatOutcomeDetails(scenario, outcome) + core::FormatRunSummary(report);
}

}  // namespace uavsim::cli
