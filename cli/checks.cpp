#include "cli/checks.hpp"

#include <algorithm>
#include <cstdio>

#include "cli/summary.hpp"
#include "loader/scenario_loader.hpp"

namespace uavsim::cli {
namespace {

std::string Fmt(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

void CheckClearance(const loader::Checks& checks, const record::RecordReader& reader, const record::RunRow& run,
                    std::vector<CheckResult>& out) {
  const std::vector<record::AgentRow> agents = reader.Agents(run.run_id);
  const std::vector<core::PairSeparation> pairs = reader.Pairs(run.run_id);
  const auto name = [&](std::uint32_t id) { return id < agents.size() ? agents[id].name : std::to_string(id); };
  std::vector<bool> named(pairs.size(), false);
  for (const loader::PairClearance& want : checks.min_clearance_pairs) {
    std::size_t found = pairs.size();
    std::string known;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const std::string a = name(pairs[i].agent_a), b = name(pairs[i].agent_b);
      if (want.pair == a + "-" + b || want.pair == b + "-" + a) found = i;
      known += (known.empty() ? "" : ", ") + a + "-" + b;
    }
    if (!run.outcome) {
      out.push_back({run.run_id, "min_clearance_m " + want.pair, false, "no outcome (run " + run.status + ")"});
      continue;
    }
    if (found == pairs.size()) {
      throw loader::ConfigError(want.where + ": run " + std::to_string(run.run_id) + " (" + run.scenario +
                                ") has no pair " + want.pair + " (pairs: " + (known.empty() ? "none" : known) + ")");
    }
    named[found] = true;
    const core::PairSeparation& p = pairs[found];
    out.push_back({run.run_id, "min_clearance_m " + want.pair, p.min_clearance_m >= want.clearance_m,
                   Fmt("%.2f m", p.min_clearance_m) + " at t=" + Fmt("%.2f s", p.time_s) +
                       ", want >= " + Fmt("%.2f m", want.clearance_m)});
  }
  if (!checks.min_clearance_default_m) return;
  if (!run.outcome) {
    out.push_back({run.run_id, "min_clearance_m", false, "no outcome (run " + run.status + ")"});
    return;
  }
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (named[i]) continue;
    const core::PairSeparation& p = pairs[i];
    const double want = *checks.min_clearance_default_m;
    out.push_back(
        {run.run_id, "min_clearance_m " + name(p.agent_a) + "-" + name(p.agent_b), p.min_clearance_m >= want,
         Fmt("%.2f m", p.min_clearance_m) + " at t=" + Fmt("%.2f s", p.time_s) + ", want >= " + Fmt("%.2f m", want)});
  }
}

CheckResult CheckWaypoints(double by_s, const record::RecordReader& reader, const record::RunRow& run) {
  CheckResult r{run.run_id, "waypoints_reached_by_s", true, ""};
  std::uint32_t reached = 0, total = 0;
  double last = 0.0;
  for (const record::AgentRow& a : reader.Agents(run.run_id)) {
    total += a.waypoints_total;
    reached += static_cast<std::uint32_t>(a.waypoint_times_s.size());
    if (a.waypoint_times_s.size() < a.waypoints_total) r.pass = false;
    for (double t : a.waypoint_times_s) {
      last = std::max(last, t);
      if (t > by_s) r.pass = false;
    }
  }
  if (!run.outcome) r.pass = false;
  r.measured = std::to_string(reached) + "/" + std::to_string(total) + " way-points, last at " + Fmt("%.2f s", last) +
               ", want all by " + Fmt("%.2f s", by_s);
  return r;
}

void CheckRun(const loader::Checks& checks, const record::RecordReader& reader, const record::RunRow& run,
              std::vector<CheckResult>& out) {
  const std::int64_t id = run.run_id;
  out.push_back({id, "complete", run.status == "complete", "status " + run.status});

  const std::vector<record::GapRow> gaps = reader.Gaps(id);
  const std::string recorded = HashHex(reader.HashOfStates(id));
  if (!gaps.empty()) {
    out.push_back({id, "states_recorded", false,
                   std::to_string(gaps.size()) + " gap(s), first at steps " + std::to_string(gaps[0].from_step) + ".." +
                       std::to_string(gaps[0].to_step) + " (" + gaps[0].reason + ")"});
  } else if (!run.outcome) {
    out.push_back(
        {id, "states_recorded", false, "no outcome to compare with (recorded states hash to " + recorded + ")"});
  } else {
    const bool same = recorded == run.outcome->state_hash;
    out.push_back({id, "states_recorded", same,
                   "recorded states hash to " + recorded + (same ? " = " : " != ") + "run state hash " +
                       run.outcome->state_hash});
  }

  const auto no_outcome = [&](const std::string& name) {
    out.push_back({id, name, false, "no outcome (run " + run.status + ")"});
  };
  if (checks.end_reason) {
    if (!run.outcome) {
      no_outcome("end_reason");
    } else {
      out.push_back({id, "end_reason", run.outcome->end_reason == *checks.end_reason,
                     run.outcome->end_reason + ", want " + *checks.end_reason});
    }
  }
  if (checks.no_collision) {
    if (!run.outcome) {
      no_outcome("no_collision");
    } else {
      const std::uint32_t n = run.outcome->collisions;
      out.push_back({id, "no_collision", *checks.no_collision ? n == 0 : n > 0,
                     std::to_string(n) + " collision(s), want " + (*checks.no_collision ? "none" : "at least one")});
    }
  }
  CheckClearance(checks, reader, run, out);
  if (checks.waypoints_reached_by_s) out.push_back(CheckWaypoints(*checks.waypoints_reached_by_s, reader, run));
  if (checks.state_hash) {
    if (!run.outcome) {
      no_outcome("state_hash");
    } else {
      out.push_back({id, "state_hash", run.outcome->state_hash == *checks.state_hash,
                     run.outcome->state_hash + ", want " + *checks.state_hash});
    }
  }
  if (checks.max_compute_us_per_step) {
    const std::optional<record::ComputeMax> m = reader.MaxComputeUs(id);
    const std::string want = ", want <= " + Fmt("%.1f us", *checks.max_compute_us_per_step);
    if (!m) {
      out.push_back({id, "max_compute_us_per_step", false, "no compute times recorded" + want});
    } else {
      const std::vector<record::AgentRow> agents = reader.Agents(id);
      const std::string agent = m->agent < agents.size() ? agents[m->agent].name : std::to_string(m->agent);
      out.push_back({id, "max_compute_us_per_step", m->compute_us <= *checks.max_compute_us_per_step,
                     Fmt("%.1f us", m->compute_us) + " (" + agent + ", step " + std::to_string(m->step) + ", of " +
                         std::to_string(m->samples) + " agent steps)" + want});
    }
  }
}

}  // namespace

std::vector<CheckResult> EvaluateChecks(const loader::Checks& checks, const record::RecordReader& reader,
                                        const std::vector<std::int64_t>& run_ids) {
  std::vector<CheckResult> out;
  std::uint64_t collided = 0;
  for (std::int64_t id : run_ids) {
    const record::RunRow run = reader.Run(id);
    CheckRun(checks, reader, run, out);
    if (run.outcome && run.outcome->collisions > 0) ++collided;
  }
  if (checks.max_collided_runs) {
    out.push_back({0, "max_collided_runs", collided <= *checks.max_collided_runs,
                   std::to_string(collided) + " of " + std::to_string(run_ids.size()) +
                       " runs collided, want <= " + std::to_string(*checks.max_collided_runs)});
  }
  return out;
}

}  // namespace uavsim::cli
