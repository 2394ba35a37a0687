// Diagnosis of the collisions of dense encounters (issue 12, sixth round).
// Runs a scenario in-process, perturbed as Monte-Carlo run `seed` is, under a
// preset, and for each collision prints what the two agents saw and did in
// the seconds before it: whether the way-point direction was blocked, whether
// every candidate was (the largest margin won), how long the partner had
// been tracked, how many obstacles blocked the way-point direction, and how
// each agent's manoeuvre changed the pair's predicted miss distance; the
// largest heading error flown with the way-point direction free in the last
// 10 s ("loop"), and each agent's closest approach to its way-point.
// Usage: dense_diag PRESET FIRST_SEED RUNS SCENARIO.yaml [--steps]
// (--steps: every step of the last 10 s). DENSE_DIAG_OBSERVED_ACCEL=F sets
// estimator.observed_accel_factor.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"

using namespace uavsim::core;

namespace {

// Closest approach over [0, horizon] of positions pa, pb flying va, vb.
double Cpa(const Eigen::Vector3d& pa, const Eigen::Vector3d& va, const Eigen::Vector3d& pb, const Eigen::Vector3d& vb,
           double horizon) {
  const Eigen::Vector3d s = pb - pa, u = vb - va;
  const double uu = u.squaredNorm();
  double t = uu > 0.0 ? -s.dot(u) / uu : 0.0;
  t = std::clamp(t, 0.0, horizon);
  return (s + u * t).norm();
}

const ObstacleDecision* Find(const Decision& d, std::uint32_t id) {
  for (const ObstacleDecision& o : d.obstacles)
    if (o.obstacle_id == id) return &o;
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: dense_diag PRESET FIRST_SEED RUNS SCENARIO.yaml [--steps]\n");
    return 2;
  }
  const std::string preset = argv[1];
  const std::uint64_t first = std::strtoull(argv[2], nullptr, 10);
  const std::uint64_t runs = std::strtoull(argv[3], nullptr, 10);
  Scenario s = uavsim::loader::LoadScenarioFile(argv[4]);
  const bool steps = argc > 5 && std::string(argv[5]) == "--steps";
  const auto cfg = PresetConfig(preset);
  if (!cfg) return 2;
  const SensorConfig sensor = s.algorithm.sensor;
  s.algorithm = *cfg;
  s.algorithm.sensor = sensor;
  if (const char* f = std::getenv("DENSE_DIAG_OBSERVED_ACCEL"))
    s.algorithm.estimator.observed_accel_factor = std::atof(f);
  const double dt = s.dt_s;
  std::printf(
      "seed pair t_c dmin | per agent (A then B): tracked_s pref_blk_4s all_blk_4s all_blk_since_s n_block@-1s "
      "partner_blocks@-1s margin@-2s margin@-1s | cpa0 cpaA cpaB cpaAB | angle_deg dz0\n");
  for (std::uint64_t seed = first; seed < first + runs; ++seed) {
    RunOptions o;
    o.keep_states = true;
    o.keep_decisions = true;
    o.perturb = true;
    const RunResult r = RunInProcess(s, seed, o);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> done;
    for (const Event& e : r.events) {
      if (e.type != EventType::kCollision) continue;
      const std::uint32_t a = e.agent_a, b = e.agent_b;
      bool seen = false;
      for (auto& p : done) seen = seen || (p.first == a && p.second == b);
      if (seen) continue;
      done.push_back({a, b});
      const std::uint64_t kc = e.step;
      const auto at = [&](std::int64_t k) -> const StepRecord& {
        return r.steps[static_cast<std::size_t>(std::clamp<std::int64_t>(k, 0, static_cast<std::int64_t>(kc)))];
      };
      const std::int64_t k0 = static_cast<std::int64_t>(kc) - static_cast<std::int64_t>(std::lround(4.0 / dt));
      // Decisions of step k are stored with the record of step k+1 (the
      // decision that produced that state); find by scanning both.
      const auto dec = [&](std::int64_t k, std::uint32_t id) -> const Decision* {
        const StepRecord& rec = at(k);
        if (id < rec.decisions.size()) return &rec.decisions[id];
        return nullptr;
      };
      std::printf("%llu %u-%u %.2f %.2f |", static_cast<unsigned long long>(seed), a, b, e.time_s, e.distance_m);
      for (int side = 0; side < 2; ++side) {
        const std::uint32_t me = side == 0 ? a : b, other = side == 0 ? b : a;
        // Tracked since.
        double tracked_s = 0.0;
        for (std::int64_t k = static_cast<std::int64_t>(kc); k >= 0; --k) {
          const Decision* d = dec(k, me);
          const ObstacleDecision* od = d ? Find(*d, other) : nullptr;
          if (!od || !od->tracked) break;
          tracked_s += dt;
        }
        int pref = 0, all = 0, nwin = 0;
        for (std::int64_t k = k0; k <= static_cast<std::int64_t>(kc); ++k) {
          const Decision* d = dec(k, me);
          if (!d) continue;
          ++nwin;
          pref += d->preferred_blocked;
          all += d->all_blocked;
        }
        double since = 0.0;
        for (std::int64_t k = static_cast<std::int64_t>(kc); k >= 0; --k) {
          const Decision* d = dec(k, me);
          if (!d || !d->all_blocked) break;
          since += dt;
        }
        const Decision* d1 = dec(static_cast<std::int64_t>(kc) - static_cast<std::int64_t>(std::lround(1.0 / dt)), me);
        const Decision* d2 = dec(static_cast<std::int64_t>(kc) - static_cast<std::int64_t>(std::lround(2.0 / dt)), me);
        int nblock = 0;
        bool partner = false;
        if (d1)
          for (const ObstacleDecision& od : d1->obstacles) {
            nblock += od.used;
            partner = partner || (od.used && od.obstacle_id == other);
          }
        // The largest heading error flown with the way-point direction free
        // in the 10 s before (a loop back to a way-point: > 1.5 rad).
        double loop = 0.0;
        for (std::int64_t k = static_cast<std::int64_t>(kc) - static_cast<std::int64_t>(std::lround(10.0 / dt));
             k <= static_cast<std::int64_t>(kc); ++k) {
          const Decision* d = k >= 0 ? dec(k, me) : nullptr;
          if (d && !d->preferred_blocked) loop = std::max(loop, std::fabs(d->heading_error_rad));
        }
        std::printf(" loop %.2f", loop);
        std::printf(" %.2f %d/%d %d/%d %.2f %d %d %.2f %.2f |", tracked_s, pref, nwin, all, nwin, since, nblock,
                    partner ? 1 : 0, d2 ? d2->chosen_margin_m : NAN, d1 ? d1->chosen_margin_m : NAN);
      }
      const AgentState& A0 = at(k0).states[a];
      const AgentState& B0 = at(k0).states[b];
      const std::int64_t k1 = static_cast<std::int64_t>(kc) - static_cast<std::int64_t>(std::lround(1.0 / dt));
      const AgentState& A1 = at(k1).states[a];
      const AgentState& B1 = at(k1).states[b];
      // Predicted miss from 4 s before with the velocities held (cpa0), with
      // A's velocity of 1 s before (cpaA), B's (cpaB), both (cpaAB), from the
      // positions of 4 s before.
      const double H = 10.0;
      const double c0 = Cpa(A0.position_enu_m, A0.velocity_enu_mps, B0.position_enu_m, B0.velocity_enu_mps, H);
      const double cA = Cpa(A0.position_enu_m, A1.velocity_enu_mps, B0.position_enu_m, B0.velocity_enu_mps, H);
      const double cB = Cpa(A0.position_enu_m, A0.velocity_enu_mps, B0.position_enu_m, B1.velocity_enu_mps, H);
      const double cAB = Cpa(A0.position_enu_m, A1.velocity_enu_mps, B0.position_enu_m, B1.velocity_enu_mps, H);
      const double cosang = A0.velocity_enu_mps.normalized().dot(B0.velocity_enu_mps.normalized());
      // Each agent's closest approach to the way-point it was flying to at
      // the collision, before it: distance, time, way-point direction blocked then.
      for (int side = 0; side < 2; ++side) {
        const std::uint32_t me = side == 0 ? a : b;
        const std::uint32_t wi = at(static_cast<std::int64_t>(kc)).states[me].waypoint_index;
        const Eigen::Vector3d wp =
            s.agents[me].waypoints_enu_m[std::min<std::size_t>(wi, s.agents[me].waypoints_enu_m.size() - 1)];
        double best = 1e300;
        std::int64_t kb = 0;
        for (std::int64_t k = 0; k <= static_cast<std::int64_t>(kc); ++k) {
          const double dist = (at(k).states[me].position_enu_m - wp).norm();
          if (dist < best) best = dist, kb = k;
        }
        const Decision* db = dec(kb, me);
        const Decision* db2 = dec(kb + 1, me);
        std::printf(" wp%u: %.1f m at %.2f s blk %d%d", me, best, kb * dt, db ? db->preferred_blocked : -1,
                    db2 ? db2->preferred_blocked : -1);
      }
      std::printf(" %.1f %.1f %.1f %.1f | %.0f %.1f\n", c0, cA, cB, cAB,
                  std::acos(std::clamp(cosang, -1.0, 1.0)) * 57.2958, B0.position_enu_m.z() - A0.position_enu_m.z());
      if (steps) {
        for (std::int64_t k = static_cast<std::int64_t>(kc) - static_cast<std::int64_t>(std::lround(10.0 / dt));
             k <= static_cast<std::int64_t>(kc); ++k) {
          const AgentState& A = at(k).states[a];
          const AgentState& B = at(k).states[b];
          std::printf("  k=%lld t=%.2f d=%.1f cpa=%.1f", static_cast<long long>(k), k * dt,
                      (A.position_enu_m - B.position_enu_m).norm(),
                      Cpa(A.position_enu_m, A.velocity_enu_mps, B.position_enu_m, B.velocity_enu_mps, H));
          for (int side = 0; side < 2; ++side) {
            const std::uint32_t me = side == 0 ? a : b, other = side == 0 ? b : a;
            const Decision* d = dec(k, me);
            const AgentState& X = side == 0 ? A : B;
            if (!d) continue;
            const ObstacleDecision* od = Find(*d, other);
            int nb = 0;
            for (const ObstacleDecision& q : d->obstacles) nb += q.used;
            std::printf(" | A%u yaw=%.2f pa=%.2f ey=%.2f ep=%.2f pb=%d ab=%d m=%.1f nb=%d tr=%d pu=%d", me,
                        X.attitude_rad.z(), X.attitude_rad.y(), d->heading_error_rad, d->elevation_error_rad,
                        d->preferred_blocked, d->all_blocked, d->chosen_margin_m, nb, od && od->tracked,
                        od && od->used);
          }
          std::printf("\n");
        }
      }
    }
    std::fflush(stdout);
  }

  return 0;
}
