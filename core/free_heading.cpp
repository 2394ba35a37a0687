#include "core/free_heading.hpp"

#include <algorithm>
#include <cmath>

#include "core/dynamics.hpp"

namespace uavsim::core {

std::vector<CandidateOffset> MakeCandidateGrid(const AvoidanceConfig& config) {
  constexpr double kPi = 3.14159265358979323846;
  const double hs = config.heading_step_rad > 0.0 ? config.heading_step_rad : kPi;
  const int kh = static_cast<int>(std::floor(kPi / hs + 1e-9));
  const double es = config.elevation_step_rad;
  const int ke = es > 0.0 ? static_cast<int>(std::floor(2.0 * config.max_elevation_rad / es + 1e-9)) : 0;
  struct Entry {
    int k, j;
    double cost;
  };
  std::vector<Entry> e;
  for (int k = -kh; k <= kh; ++k) {
    if (k == kh && std::fabs(kh * hs - kPi) < 1e-9 && kh > 0) continue;  // -pi and +pi coincide
    for (int j = -ke; j <= ke; ++j) e.push_back({k, j, std::fabs(k * hs) + std::fabs(j * es)});
  }
  // Right (negative yaw offset) before left, level before climbing before
  // descending at equal cost: a deterministic rule both agents share.
  const auto rank = [](int v) { return v == 0 ? 0 : (v < 0 ? 2 * -v - 1 : 2 * v); };
  std::stable_sort(e.begin(), e.end(), [&](const Entry& a, const Entry& b) {
    if (a.cost != b.cost) return a.cost < b.cost - 1e-12;
    if (std::abs(a.k) != std::abs(b.k)) return std::abs(a.k) < std::abs(b.k);
    if (rank(a.k) != rank(b.k)) return rank(a.k) < rank(b.k);
    return rank(-a.j) < rank(-b.j);
  });
  std::vector<CandidateOffset> out;
  out.reserve(e.size());
  for (const Entry& x : e) out.push_back({x.k * hs, x.j * es});
  return out;
}

double FirstConflictTime(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps,
                         const Eigen::Vector3d& candidate_velocity_mps, double horizon_s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double share = o.share > 1e-6 ? o.share : 1e-6;
  const Eigen::Vector3d v_eff = own_velocity_mps + (candidate_velocity_mps - own_velocity_mps) / share;
  const Eigen::Vector3d u = o.velocity_mps - v_eff;  // obstacle relative to the agent
  const Eigen::Vector3d& s = o.position_m;
  const double r0 = o.safe_radius_m + o.position_radius_m;
  const double a = o.velocity_radius_mps;
  const double delta = s.squaredNorm();
  const double gamma = s.dot(u);
  if (delta <= r0 * r0) {
    // Inside the (inflated) safe sphere: free only if separating faster than
    // the uncertainty grows.
    const double range = std::sqrt(delta);
    return range > 0.0 && gamma / range > a ? kInf : 0.0;
  }
  // |s + u t|^2 - (r0 + a t)^2 = A t^2 + 2 B t + C, C > 0.
  const double A = u.squaredNorm() - a * a;
  const double B = gamma - r0 * a;
  const double C = delta - r0 * r0;
  double t;
  if (std::fabs(A) < 1e-12) {
    if (B >= 0.0) return kInf;
    t = -C / (2.0 * B);
  } else {
    if (A > 0.0 && B >= 0.0) return kInf;  // both roots behind
    const double disc = B * B - A * C;
    if (disc <= 0.0) return kInf;  // A > 0 here: never closer than r0
    t = (-B - std::sqrt(disc)) / A;
  }
  return t >= 0.0 && t <= horizon_s ? t : kInf;
}

double FirstConflictTimeWithLag(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps,
                                const Eigen::Vector3d& candidate_velocity_mps, double lag_s, double horizon_s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!(lag_s > 0.0)) return FirstConflictTime(o, own_velocity_mps, candidate_velocity_mps, horizon_s);
  const double lag = std::min(lag_s, horizon_s);
  // Before the turn takes effect: the current velocity.
  const double t1 = FirstConflictTime(o, own_velocity_mps, own_velocity_mps, lag);
  if (t1 < kInf) return t1;
  if (lag >= horizon_s) return kInf;
  // After it: from where the pair is at the lag, with the boxes grown.
  ConeObstacle later = o;
  later.position_m = o.position_m + (o.velocity_mps - own_velocity_mps) * lag;
  later.position_radius_m = o.position_radius_m + o.velocity_radius_mps * lag;
  const double t2 = FirstConflictTime(later, own_velocity_mps, candidate_velocity_mps, horizon_s - lag);
  return t2 < kInf ? lag + t2 : kInf;
}

FreeHeadingResult ChooseFreeHeading(const std::vector<ConeObstacle>& obstacles,
                                    const std::vector<CandidateOffset>& grid, const Eigen::Vector3d& own_velocity_mps,
                                    double speed_mps, double preferred_yaw_rad, double preferred_path_angle_rad,
                                    const AvoidanceConfig& config, const TurnLimits& limits) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double horizon = config.cone_horizon_s;
  FreeHeadingResult r;
  r.yaw_rad = preferred_yaw_rad;
  r.path_angle_rad = preferred_path_angle_rad;
  if (obstacles.empty()) return r;

  // Nearest first, so a blocked candidate is usually found at once.
  std::vector<std::size_t> order(obstacles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double da = obstacles[a].position_m.squaredNorm(), db = obstacles[b].position_m.squaredNorm();
    return da != db ? da < db : a < b;
  });

  const bool lagged = config.turn_model == TurnModel::kAccelLimited;
  const double own_speed = own_velocity_mps.norm();
  const double own_yaw = std::atan2(own_velocity_mps.y(), own_velocity_mps.x());
  const double own_el = std::atan2(own_velocity_mps.z(), std::hypot(own_velocity_mps.x(), own_velocity_mps.y()));
  // Half of a rest-to-rest turn at the acceleration limits, per axis.
  const auto lag_for = [&](double yaw, double el) {
    if (!lagged || own_speed < 1e-9) return 0.0;
    const double dy = std::fabs(WrapAngle(yaw - own_yaw)), de = std::fabs(el - own_el);
    const double ly = limits.yaw_accel_radps2 > 0.0 ? std::sqrt(dy / limits.yaw_accel_radps2) : 0.0;
    const double le = limits.pitch_accel_radps2 > 0.0 ? std::sqrt(de / limits.pitch_accel_radps2) : 0.0;
    return std::max(ly, le);
  };
  const Eigen::Vector3d preferred = speed_mps * FlightDirection(preferred_path_angle_rad, preferred_yaw_rad);
  const double preferred_lag = lag_for(preferred_yaw_rad, preferred_path_angle_rad);
  double preferred_first = kInf;
  for (std::size_t i : order) {
    const double t = FirstConflictTimeWithLag(obstacles[i], own_velocity_mps, preferred, preferred_lag, horizon);
    if (t < kInf) {
      r.blocking.push_back(i);
      preferred_first = std::min(preferred_first, t);
    }
  }
  std::sort(r.blocking.begin(), r.blocking.end());
  if (r.blocking.empty()) return r;
  r.preferred_free = false;

  const double max_el = config.max_elevation_rad;
  double best_first = preferred_first;
  double best_yaw = preferred_yaw_rad, best_el = preferred_path_angle_rad;
  for (const CandidateOffset& c : grid) {
    if (c.heading_rad == 0.0 && c.elevation_rad == 0.0) continue;  // the preferred: done
    const double el = preferred_path_angle_rad + c.elevation_rad;
    if (std::fabs(el) > max_el + 1e-9 && c.elevation_rad != 0.0) continue;
    const double yaw = WrapAngle(preferred_yaw_rad + c.heading_rad);
    const Eigen::Vector3d v = speed_mps * FlightDirection(el, yaw);
    const double lag = lag_for(yaw, el);
    double first = kInf;
    for (std::size_t i : order) {
      first = std::min(first, FirstConflictTimeWithLag(obstacles[i], own_velocity_mps, v, lag, horizon));
      if (first <= best_first) break;  // cannot beat the best so far
    }
    if (first == kInf) {  // free: the first free candidate in preference order
      r.yaw_rad = yaw;
      r.path_angle_rad = el;
      r.first_conflict_s = kInf;
      return r;
    }
    if (first > best_first) {
      best_first = first;
      best_yaw = yaw;
      best_el = el;
    }
  }
  r.blocked = true;
  r.yaw_rad = best_yaw;
  r.path_angle_rad = best_el;
  r.first_conflict_s = best_first;
  return r;
}

}  // namespace uavsim::core
