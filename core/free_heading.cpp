#include "core/free_heading.hpp"

#include <algorithm>
#include <cmath>

#include "core/dynamics.hpp"

namespace uavsim::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

// WrapAngle without its remainder where the angle is in (-pi, pi] already:
// there remainder returns it unchanged, so the value is the same.
inline double Wrap(double a) { return a > -kPi && a <= kPi ? a : WrapAngle(a); }

// The obstacle's share and the height of its position (mid [S]) decide.
Eigen::Vector3d EffectiveVelocity(double obstacle_share, double position_z_m, const Eigen::Vector3d& own_velocity_mps,
                                  const Eigen::Vector3d& candidate_velocity_mps) {
  const double share = obstacle_share > 1e-6 ? obstacle_share : 1e-6;
  const Eigen::Vector3d change = candidate_velocity_mps - own_velocity_mps;
  Eigen::Vector3d v_eff = own_velocity_mps + change / share;
  // Vertically the pair has no shared rule like "both to the right": a
  // climb is credited reciprocally only away from the obstacle's side
  // (which the obstacle sees mirrored), a climb toward it at face value.
  if (change.z() * position_z_m >= 0.0) v_eff.z() = candidate_velocity_mps.z();
  return v_eff;
}
Eigen::Vector3d EffectiveVelocity(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps,
                                  const Eigen::Vector3d& candidate_velocity_mps) {
  return EffectiveVelocity(o.share, o.position_m.z(), own_velocity_mps, candidate_velocity_mps);
}

}  // namespace

std::vector<CandidateOffset> MakeCandidateGrid(const AvoidanceConfig& config) {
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
    for (int j = -ke; j <= ke; ++j) {
      e.push_back({k, j, std::fabs(k * hs) + config.vertical_cost_weight * std::fabs(j * es)});
    }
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
  for (const Entry& x : e) out.push_back({x.k * hs, x.j * es, x.k + kh, x.j + ke});
  return out;
}

double FirstConflictTime(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps,
                         const Eigen::Vector3d& candidate_velocity_mps, double horizon_s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d v_eff = EffectiveVelocity(o, own_velocity_mps, candidate_velocity_mps);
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

namespace {

// ConflictMargin in two parts: what does not depend on the horizon (the
// relative motion and the unclamped minimiser of f), and its value over a
// horizon. So the margin over the turn lag of a candidate, flown at the
// current velocity, is set up once per obstacle and step.
struct MarginSetup {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();                    // mid [S]
  Eigen::Vector3d u = Eigen::Vector3d::Zero();                    // obstacle relative to the agent
  double r0 = 0.0;                                                // R + rho_S
  double a = 0.0;                                                 // rho_v
  double t_min = 0.0;                                             // stationary point of f; +inf if f never rises
  double t_closest = 0.0;                                         // closest approach of s + u t
  double growth_limit = std::numeric_limits<double>::infinity();  // the growth a t stops here
  bool box = false;                                               // ConeUncertainty::kBox: r0 = R alone
  Eigen::Vector3d hs = Eigen::Vector3d::Zero();                   // rad [S] per axis (box)
  Eigen::Vector3d hv = Eigen::Vector3d::Zero();                   // rad [v_b] per axis (box)
};

// The parts of a cone that flying the current velocity for a while moves
// or grows: the set-ups below take them apart from the cone, so that a
// margin after the turn lag needs no copy of the whole cone.
struct ConePlace {
  Eigen::Vector3d position_m;
  double position_radius_m;
  Eigen::Vector3d position_half_m;
  double growth_limit_s;
};
ConePlace PlaceOf(const ConeObstacle& o) {
  return {o.position_m, o.position_radius_m, o.position_half_m, o.growth_limit_s};
}
// The obstacle as the agent sees it after flying its current velocity for
// lag_s: moved, its position box grown by the velocity box over the lag
// (up to the growth limit), the rest of the limit left.
ConePlace PlaceAfterLag(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps, double lag_s) {
  ConePlace p;
  p.position_m = o.position_m + (o.velocity_mps - own_velocity_mps) * lag_s;
  if (o.growth_limit_s < std::numeric_limits<double>::infinity()) {
    const double grown = std::clamp(lag_s, 0.0, std::max(0.0, o.growth_limit_s));
    p.position_radius_m = o.position_radius_m + o.velocity_radius_mps * grown;
    p.position_half_m = o.position_half_m + o.velocity_half_mps * grown;
    p.growth_limit_s = o.growth_limit_s - grown;
  } else {
    p.position_radius_m = o.position_radius_m + o.velocity_radius_mps * lag_s;
    p.position_half_m = o.position_half_m + o.velocity_half_mps * lag_s;
    p.growth_limit_s = o.growth_limit_s;
  }
  return p;
}

// The margin's set-up of cone `o` placed at `at`.
MarginSetup SetUpMargin(const ConeObstacle& o, const ConePlace& at, const Eigen::Vector3d& own_velocity_mps,
                        const Eigen::Vector3d& candidate_velocity_mps) {
  const Eigen::Vector3d v_eff = EffectiveVelocity(o.share, at.position_m.z(), own_velocity_mps, candidate_velocity_mps);
  MarginSetup m;
  m.u = o.velocity_mps - v_eff;
  m.s = at.position_m;
  m.r0 = o.safe_radius_m + at.position_radius_m;
  m.a = o.velocity_radius_mps;
  if (o.box) {
    m.box = true;
    m.r0 = o.safe_radius_m;
    m.hs = at.position_half_m;
    m.hv = o.velocity_half_mps;
    m.growth_limit = at.growth_limit_s;
    return m;
  }
  // f(t) = |s + u t| - (r0 + a t) is convex: its minimum over [0, T] is at
  // the stationary point, clamped. With x = t - t_c (t_c the closest
  // approach, d its distance): |u|^2 x / sqrt(|u|^2 x^2 + d^2) = a gives
  // x = a d / sqrt(|u|^2 (|u|^2 - a^2)). If |u| <= a, f never rises: t = T.
  const double uu = m.u.squaredNorm();
  const double a = m.a;
  m.growth_limit = at.growth_limit_s;
  m.t_min = std::numeric_limits<double>::infinity();
  if (m.growth_limit < std::numeric_limits<double>::infinity() && uu > 1e-18) m.t_closest = -m.s.dot(m.u) / uu;
  if (uu > a * a && uu > 1e-18) {
    const double su = m.s.dot(m.u);
    const double tc = -su / uu;
    const double d = std::sqrt(std::max(0.0, m.s.squaredNorm() - su * su / uu));
    m.t_min = tc + a * d / std::sqrt(uu * (uu - a * a));
  }
  return m;
}
MarginSetup SetUpMargin(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps,
                        const Eigen::Vector3d& candidate_velocity_mps) {
  return SetUpMargin(o, PlaceOf(o), own_velocity_mps, candidate_velocity_mps);
}
// SetUpMargin of the cone placed where it is after flying the current
// velocity for lag_s (PlaceAfterLag).
MarginSetup SetUpAfterLag(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps, double lag_s,
                          const Eigen::Vector3d& candidate_velocity_mps) {
  return SetUpMargin(o, PlaceAfterLag(o, own_velocity_mps, lag_s), own_velocity_mps, candidate_velocity_mps);
}

// Ascending order of a few times (an insertion sort: std::sort on these
// small arrays trips GCC's array-bounds warning).
void SortFew(double* t, int n) {
  for (int i = 1; i < n; ++i) {
    const double v = t[i];
    int j = i;
    for (; j > 0 && t[j - 1] > v; --j) t[j] = t[j - 1];
    t[j] = v;
  }
}

// The box margin of MarginSetup `m` at time t: the signed distance from the
// origin to the box B(t), minus R.
double BoxMarginAt(const MarginSetup& m, double t) {
  const double grown = std::min(t, m.growth_limit);
  double out2 = 0.0, gmax = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double g = std::fabs(m.s[i] + m.u[i] * t) - (m.hs[i] + m.hv[i] * grown);
    if (g > 0.0) out2 += g * g;
    gmax = std::max(gmax, g);
  }
  return (gmax > 0.0 ? std::sqrt(out2) : gmax) - m.r0;
}

// The per-axis g_i(t) = |m_i(t)| - h_i(t) as alpha_i + beta_i t on a piece
// of [0, T] between the primary breakpoints below (where every g_i is
// affine), from a time `tm` inside it.
struct AffineG {
  double alpha[3], beta[3];
};
AffineG AffineAt(const MarginSetup& m, double tm) {
  AffineG g;
  for (int i = 0; i < 3; ++i) {
    const double sg = m.s[i] + m.u[i] * tm >= 0.0 ? 1.0 : -1.0;
    g.alpha[i] = sg * m.s[i] - m.hs[i];
    g.beta[i] = sg * m.u[i];
    if (tm < m.growth_limit) {
      g.beta[i] -= m.hv[i];
    } else {
      g.alpha[i] -= m.hv[i] * m.growth_limit;
    }
  }
  return g;
}

// Whether the signed distance d (the header's kBox paragraph) does not fall
// just after t, where `g` holds on a right neighbourhood of t: outside (some
// g_i > 0) d = |max(g, 0)|, whose derivative has the sign of the sum of g_i
// beta_i over the positive g_i; on the box's surface with an axis leaving
// it, d rises; inside, d = max_i g_i, whose right derivative is the largest
// beta_i among the largest g_i.
bool RisesAfter(const AffineG& g, double t) {
  double v[3], gmax = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    v[i] = g.alpha[i] + g.beta[i] * t;
    gmax = std::max(gmax, v[i]);
  }
  if (gmax > 0.0) {
    double slope = 0.0;
    for (int i = 0; i < 3; ++i) {
      if (v[i] > 0.0) slope += v[i] * g.beta[i];
    }
    return slope >= 0.0;
  }
  double slope = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (v[i] == gmax) slope = std::max(slope, g.beta[i]);
  }
  return slope >= 0.0;
}

// The minimum of BoxMarginAt over [0, T] (the header's kBox paragraph). d is
// convex, so its minimiser is where its right derivative first stops being
// negative: first among the primary breakpoints (0, the growth limit, the
// kinks of |m_i(t)|, T), which cut [0, T] into pieces on which every g_i is
// affine; then, on the piece found, among the zeros and pairwise crossings
// of the g_i, which cut it into parts where d is either |max(g, 0)| with a
// fixed set of positive axes (smooth: its stationary point in closed form)
// or a single affine g_i (least at the part's end). Only the signs of
// derivatives are taken until the minimiser is known, then d once there.
// `stop`: a test of a value; a probe at the midpoints' closest approach (an
// upper bound of the minimum, usually near it) that passes it is returned
// at once, and `stopped` set.
// `argmin`, if given: where the returned value is taken (not with `stopped`).
template <class Stop>
double BoxMarginOver(const MarginSetup& m, double T, const Stop& stop, bool& stopped, double* argmin = nullptr) {
  stopped = false;
  T = std::max(0.0, T);
  const double uu = m.u.squaredNorm();
  const double t_probe = uu > 0.0 ? std::clamp(-m.s.dot(m.u) / uu, 0.0, T) : 0.0;
  const double probe = BoxMarginAt(m, t_probe);
  if (stop(probe)) {
    stopped = true;
    return probe;
  }
  // The least of the probe and the values at `ts`, and where it is.
  const auto least = [&](std::initializer_list<double> ts) {
    double best = probe, at = t_probe;
    for (const double t : ts) {
      const double v = BoxMarginAt(m, t);
      if (v < best) best = v, at = t;
    }
    if (argmin != nullptr) *argmin = at;
    return best;
  };
  if (!(T > 0.0)) return least({0.0});
  double p[6];
  int np = 0;
  p[np++] = 0.0;
  if (m.growth_limit > 0.0 && m.growth_limit < T) p[np++] = m.growth_limit;
  for (int i = 0; i < 3; ++i) {
    if (m.u[i] != 0.0) {
      const double k = -m.s[i] / m.u[i];
      if (k > 0.0 && k < T) p[np++] = k;
    }
  }
  p[np++] = T;
  SortFew(p, np);
  // The piece (a, b] holding the minimiser (p[1] > p[0]: the others lie in
  // (0, T)), with its coefficients g; at p[0] = 0 if d rises from there.
  double a = p[0], b = p[1];
  AffineG g = AffineAt(m, 0.5 * (a + b));
  if (RisesAfter(g, a)) return least({a});
  for (int k = 1; k + 1 < np; ++k) {
    if (!(p[k + 1] > p[k])) continue;  // a breakpoint counted twice
    const AffineG next = AffineAt(m, 0.5 * (p[k] + p[k + 1]));
    if (RisesAfter(next, p[k])) break;
    a = p[k];
    b = p[k + 1];
    g = next;
  }
  double z[7];
  int nz = 0;
  for (int i = 0; i < 3; ++i) {
    if (g.beta[i] != 0.0) {
      const double t = -g.alpha[i] / g.beta[i];
      if (t > a && t < b) z[nz++] = t;
    }
    const int j = (i + 1) % 3;
    if (g.beta[i] != g.beta[j]) {
      const double t = (g.alpha[j] - g.alpha[i]) / (g.beta[i] - g.beta[j]);
      if (t > a && t < b) z[nz++] = t;
    }
  }
  SortFew(z, nz);
  z[nz++] = b;
  // The part (a, e] holding the minimiser: the first whose end d does not fall after.
  double e = b;
  for (int q = 0; q < nz; ++q) {
    e = z[q];
    if (q + 1 == nz || RisesAfter(g, e)) break;
    a = e;
  }
  // On (a, e): outside, the stationary point of |max(g, 0)| (clamped);
  // inside, a single affine g_i falling to e. The value at a too: where a
  // is a crossing of two g_i equal up to rounding, the sign taken there may
  // be the lesser slope's, and the minimiser a itself.
  const double tm = 0.5 * (a + e);
  double ab = 0.0, bb = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (g.alpha[i] + g.beta[i] * tm > 0.0) ab += g.alpha[i] * g.beta[i], bb += g.beta[i] * g.beta[i];
  }
  const double t = bb > 0.0 ? std::clamp(-ab / bb, a, e) : e;
  return least({a, t});
}

double MarginOver(const MarginSetup& m, double horizon_s) {
  const double T = std::max(0.0, horizon_s);
  if (m.box) {
    bool stopped = false;
    return BoxMarginOver(
        m, T, [](double) { return false; }, stopped);
  }
  if (!(m.growth_limit < T)) {
    const double t = std::clamp(m.t_min, 0.0, T);  // +inf gives T
    return (m.s + m.u * t).norm() - (m.r0 + m.a * t);
  }
  // Growing up to the limit L, then a constant radius: the least of the
  // convex part's minimum over [0, L] and the closest approach in [L, T].
  const double L = std::max(0.0, m.growth_limit);
  const double t1 = std::clamp(m.t_min, 0.0, L);
  const double t2 = std::clamp(m.t_closest, L, T);
  return std::min((m.s + m.u * t1).norm() - (m.r0 + m.a * t1), (m.s + m.u * t2).norm() - (m.r0 + m.a * L));
}

}  // namespace

double ConflictMargin(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps,
                      const Eigen::Vector3d& candidate_velocity_mps, double horizon_s) {
  return MarginOver(SetUpMargin(o, own_velocity_mps, candidate_velocity_mps), horizon_s);
}

double ConflictMarginWithLag(const ConeObstacle& o, const Eigen::Vector3d& own_velocity_mps,
                             const Eigen::Vector3d& candidate_velocity_mps, double lag_s, double horizon_s) {
  if (!(lag_s > 0.0)) return ConflictMargin(o, own_velocity_mps, candidate_velocity_mps, horizon_s);
  const double lag = std::min(lag_s, horizon_s);
  const double m1 = ConflictMargin(o, own_velocity_mps, own_velocity_mps, lag);
  if (lag >= horizon_s) return m1;
  return std::min(m1, MarginOver(SetUpAfterLag(o, own_velocity_mps, lag, candidate_velocity_mps), horizon_s - lag));
}

FreeHeadingResult ChooseFreeHeading(const std::vector<ConeObstacle>& obstacles,
                                    const std::vector<CandidateOffset>& grid, const Eigen::Vector3d& own_velocity_mps,
                                    double speed_mps, double preferred_yaw_rad, double preferred_path_angle_rad,
                                    const AvoidanceConfig& config, const TurnLimits& limits) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kTie = 1e-9;  // margins within this are equal
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  const double horizon = config.cone_horizon_s;
  FreeHeadingResult r;
  r.yaw_rad = preferred_yaw_rad;
  r.path_angle_rad = preferred_path_angle_rad;
  if (obstacles.empty()) return r;
  const std::size_t n = obstacles.size();

  const bool lagged = config.turn_model == TurnModel::kAccelLimited;
  const double own_speed = own_velocity_mps.norm();
  const double own_yaw = std::atan2(own_velocity_mps.y(), own_velocity_mps.x());
  const double own_el = std::atan2(own_velocity_mps.z(), std::hypot(own_velocity_mps.x(), own_velocity_mps.y()));
  // Half of a rest-to-rest turn at the acceleration limits, per axis, from
  // the absolute yaw and path-angle changes.
  const auto lag_for = [&](double dy, double de) {
    if (!lagged || own_speed < 1e-9) return 0.0;
    const double ly = limits.yaw_accel_radps2 > 0.0 ? std::sqrt(dy / limits.yaw_accel_radps2) : 0.0;
    const double le = limits.pitch_accel_radps2 > 0.0 ? std::sqrt(de / limits.pitch_accel_radps2) : 0.0;
    return std::max(ly, le);
  };
  const double wv = config.vertical_cost_weight;
  const double wt = config.turn_cost_weight;
  const Eigen::Vector3d preferred = speed_mps * FlightDirection(preferred_path_angle_rad, preferred_yaw_rad);
  const double preferred_lag =
      lag_for(std::fabs(Wrap(preferred_yaw_rad - own_yaw)), std::fabs(preferred_path_angle_rad - own_el));
  // Per obstacle, once per step: the margin's set-up at the current
  // velocity, which every candidate flies for its turn lag.
  // For the box cones also the least of that part over the whole horizon and
  // where it is taken: the part over a lag L is the minimum over [0, L] of a
  // convex function, so it is that least if L reaches its time, else the
  // value at L.
  std::vector<MarginSetup> before(n);
  std::vector<double> before_min(n, kInf), before_at(n, 0.0);
  const auto set_up_before = [&](const std::vector<ConeObstacle>& cones) {
    for (std::size_t i = 0; i < n; ++i) {
      before[i] = SetUpMargin(cones[i], own_velocity_mps, own_velocity_mps);
      if (before[i].box) {
        bool stopped = false;
        before_min[i] = BoxMarginOver(
            before[i], horizon, [](double) { return false; }, stopped, &before_at[i]);
      }
    }
  };
  set_up_before(obstacles);

  // ConflictMarginWithLag, the part over the lag from the set-up above.
  const auto margin_with_lag = [&](std::size_t i, const Eigen::Vector3d& v, double lag_s) {
    const ConeObstacle& o = obstacles[i];
    if (!o.box || !(lag_s > 0.0)) return ConflictMarginWithLag(o, own_velocity_mps, v, lag_s, horizon);
    const double lag = std::min(lag_s, horizon);
    const double m1 = lag >= before_at[i] ? before_min[i] : BoxMarginAt(before[i], lag);
    if (lag >= horizon) return m1;
    return std::min(m1, MarginOver(SetUpAfterLag(o, own_velocity_mps, lag, v), horizon - lag));
  };
  double preferred_margin = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = margin_with_lag(i, preferred, preferred_lag);
    if (m <= 0.0) r.blocking.push_back(i);
    preferred_margin = std::min(preferred_margin, m);
  }
  r.worst_margin_m = preferred_margin;
  if (r.blocking.empty()) return r;
  r.preferred_free = false;

  // The passing convention's obstacles: those blocking the preferred
  // direction that converge at the current velocity. A candidate breaks the
  // convention if, flown against one of them, the pair's relative motion
  // circles clockwise (both agents of the pair see the same sign).
  std::vector<std::size_t> ruled;
  if (config.passing_rule == PassingRule::kCounterClockwise) {
    for (std::size_t i : r.blocking) {
      const ConeObstacle& o = obstacles[i];
      const double vv = o.velocity_mps.norm() * own_velocity_mps.norm();
      const bool head_on =
          vv > 0.0 && o.velocity_mps.dot(own_velocity_mps) <= std::cos(config.passing_rule_angle_rad) * vv;
      if (head_on && o.position_m.dot(o.velocity_mps - own_velocity_mps) < 0.0) ruled.push_back(i);
    }
  }
  const auto breaks_rule = [&](const Eigen::Vector3d& v) {
    for (std::size_t i : ruled) {
      const ConeObstacle& o = obstacles[i];
      const Eigen::Vector3d u = o.velocity_mps - EffectiveVelocity(o, own_velocity_mps, v);
      if (o.position_m.x() * u.y() - o.position_m.y() * u.x() < 0.0) return true;
    }
    return false;
  };

  // Nearest first, so a blocked candidate is usually found at once.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double da = obstacles[a].position_m.squaredNorm(), db = obstacles[b].position_m.squaredNorm();
    return da != db ? da < db : a < b;
  });

  // ConflictMarginWithLag of velocity v against obstacle i, but if the part
  // before the turn already `loses` (a test of it) that part alone: then
  // an upper bound of the margin, and `partial` says so.
  const std::vector<ConeObstacle>* margin_cones = &obstacles;  // what lag_margin measures against
  // ConeUncertainty::kBox: the same obstacles with the circumscribed
  // spheres, whose margin (a closed form) is a lower bound of the box
  // margin at every time, so also of its minimum.
  bool any_box = false;
  for (const ConeObstacle& o : obstacles) any_box = any_box || o.box;
  std::vector<ConeObstacle> spheres;
  std::vector<MarginSetup> before_sphere;
  if (any_box) {
    spheres = obstacles;
    before_sphere.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      spheres[i].box = false;
      before_sphere[i] = SetUpMargin(spheres[i], own_velocity_mps, own_velocity_mps);
    }
  }
  // The lower bound of lag_margin from the spheres (kBox cones only).
  const auto sphere_margin = [&](std::size_t i, const Eigen::Vector3d& v, double lag_s) {
    const ConeObstacle& o = spheres[i];
    if (!(lag_s > 0.0)) return ConflictMargin(o, own_velocity_mps, v, horizon);
    const double lag = std::min(lag_s, horizon);
    const double m1 = MarginOver(before_sphere[i], lag);
    if (lag >= horizon) return m1;
    return std::min(m1, MarginOver(SetUpAfterLag(o, own_velocity_mps, lag, v), horizon - lag));
  };
  // The slack that keeps the bound below the box margin through rounding.
  constexpr double kBoundSlack = 1e-6;
  // lag_margin(i, ...) where the caller takes the least of it and `floor`:
  // a box obstacle whose sphere bound is at least floor cannot lower that
  // least, so the bound is returned instead of the exact margin (the same
  // least, bit for bit, for a fraction of the cost).
  bool used_bound = false;  // lag_margin returned the bound
  // `likely_loses`: the obstacle is expected to make the candidate lose (the
  // one that made the last evaluation lose): no bound is tried first.
  const auto lag_margin = [&](std::size_t i, const Eigen::Vector3d& v, double lag_s, const auto& loses, bool& partial,
                              double floor, bool likely_loses = false) {
    const ConeObstacle& o = (*margin_cones)[i];
    partial = false;
    used_bound = false;
    if (o.box && margin_cones == &obstacles && floor < kInf && !likely_loses) {
      const double bound = sphere_margin(i, v, lag_s);
      if (bound >= floor + kBoundSlack) {
        used_bound = true;
        return bound;
      }
    }
    if (o.box) {
      // The exact box margin, but a part that already `loses` at its
      // primary points is returned as it is: an upper bound, `partial`.
      bool stopped = false;
      if (!(lag_s > 0.0)) {
        const double m = BoxMarginOver(SetUpMargin(o, own_velocity_mps, v), horizon, loses, stopped);
        partial = stopped;
        return m;
      }
      const double lag = std::min(lag_s, horizon);
      const double m1 = lag >= before_at[i] ? before_min[i] : BoxMarginAt(before[i], lag);
      if (lag >= horizon || loses(m1)) {
        partial = lag < horizon;
        return m1;
      }
      const double m2 = BoxMarginOver(SetUpAfterLag(o, own_velocity_mps, lag, v), horizon - lag, loses, stopped);
      partial = stopped;
      return std::min(m1, m2);
    }
    if (!(lag_s > 0.0)) return ConflictMargin(o, own_velocity_mps, v, horizon);
    const double lag = std::min(lag_s, horizon);
    const double m1 = MarginOver(before[i], lag);
    if (lag >= horizon) return m1;
    if (loses(m1)) {
      partial = true;
      return m1;
    }
    return std::min(m1, MarginOver(SetUpAfterLag(o, own_velocity_mps, lag, v), horizon - lag));
  };
  const auto blocks = [](double m) { return m <= 0.0; };
  bool partial = false;

  const double max_el = config.max_elevation_rad;
  const auto valid = [&](const CandidateOffset& c) {
    const double el = preferred_path_angle_rad + c.elevation_rad;
    return !(std::fabs(el) > max_el + 1e-9 && c.elevation_rad != 0.0);
  };
  // The trigonometry of each distinct heading and path angle, once per step
  // (FlightDirection's arithmetic, so the velocities are the same bits).
  struct Trig {
    double angle = 0.0, cos = 1.0, sin = 0.0;
    bool done = false;
  };
  std::vector<Trig> yaw_trig, el_trig;
  const auto trig = [](std::vector<Trig>& table, int slot, double angle) -> const Trig& {
    const std::size_t k = slot >= 0 ? static_cast<std::size_t>(slot) : 0;
    if (k >= table.size()) table.resize(k + 1);
    Trig& t = table[k];
    if (!t.done || !(t.angle == angle && std::signbit(t.angle) == std::signbit(angle))) {
      t = {angle, std::cos(angle), std::sin(angle), true};
    }
    return t;
  };
  // A candidate as evaluated in this step: direction, cost, turn lag, and the
  // least of the margins computed so far (an upper bound of its margin, and
  // the margin itself once every obstacle is in it).
  struct Evaluated {
    std::size_t grid_index = 0;
    bool complete = false;
    double yaw_rad = 0.0, path_angle_rad = 0.0, cost = 0.0, lag_s = 0.0;
    double margin_bound_m = std::numeric_limits<double>::infinity();
    bool breaks_rule = false;         // breaks the passing convention
    double heading_offset_rad = 0.0;  // from the preferred yaw (the grid's or a refinement's)
    Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  };
  std::vector<Evaluated> cand;  // in grid order
  cand.reserve(64);
  // A candidate of offset c; `g` its grid index, or grid.size() for a
  // refinement (between the grid's headings: its trigonometry computed here).
  const auto evaluate_offset = [&](const CandidateOffset& c, std::size_t g, double pref_cost) {
    Evaluated e;
    e.grid_index = g;
    e.heading_offset_rad = c.heading_rad;
    e.path_angle_rad = preferred_path_angle_rad + c.elevation_rad;
    e.yaw_rad = Wrap(preferred_yaw_rad + c.heading_rad);
    const double dy = std::fabs(Wrap(e.yaw_rad - own_yaw)), de = std::fabs(e.path_angle_rad - own_el);
    e.cost = pref_cost + wt * (dy + wv * de);
    e.lag_s = lag_for(dy, de);
    if (g < grid.size()) {
      const Trig& ty = trig(yaw_trig, c.heading_slot, e.yaw_rad);
      const Trig& te = trig(el_trig, c.elevation_slot, e.path_angle_rad);
      e.velocity_mps = speed_mps * Eigen::Vector3d(te.cos * ty.cos, te.cos * ty.sin, te.sin);
    } else {
      e.velocity_mps = speed_mps * FlightDirection(e.path_angle_rad, e.yaw_rad);
    }
    e.breaks_rule = !ruled.empty() && breaks_rule(e.velocity_mps);
    if (e.breaks_rule) e.cost += config.passing_rule_cost_rad;
    return e;
  };
  const auto evaluate = [&](std::size_t g, double pref_cost) { return evaluate_offset(grid[g], g, pref_cost); };
  const auto pref_cost_of = [&](const CandidateOffset& c) {
    return std::fabs(c.heading_rad) + wv * std::fabs(c.elevation_rad);
  };
  // Refinement (AvoidanceConfig::heading_refinements): the offsets half a
  // grid step to either side of `centre`'s heading, then a quarter step
  // around the better, and so on; `consider` takes each refined candidate
  // and returns the best so far (possibly it).
  const double refine_step = config.heading_step_rad > 0.0 ? config.heading_step_rad : kPi;
  const auto refine = [&](const Evaluated& centre, const auto& consider) {
    double h = centre.heading_offset_rad;
    const double el_off = centre.path_angle_rad - preferred_path_angle_rad;
    double step = refine_step;
    for (int level = 0; level < config.heading_refinements; ++level) {
      step *= 0.5;
      double next = h;
      for (const double sign : {-1.0, 1.0}) {
        const CandidateOffset c{h + sign * step, el_off};
        if (std::fabs(c.heading_rad) > kPi) continue;
        next = consider(evaluate_offset(c, grid.size(), pref_cost_of(c))).heading_offset_rad;
      }
      h = next;
    }
  };

  // 1. The cheapest free candidate. The grid is in ascending preference cost
  // and the total cost is at least that, so the scan stops once the
  // preference cost alone reaches the best total. Whether a candidate is
  // free does not depend on the order the obstacles are tested in, so the
  // obstacle that blocked the last candidate is tested first.
  std::vector<std::size_t> probe = order;
  double best_cost = kInf;
  std::size_t best = kNone;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const CandidateOffset& c = grid[g];
    if (c.heading_rad == 0.0 && c.elevation_rad == 0.0) continue;  // the preferred: blocked
    const double pref_cost = pref_cost_of(c);
    if (pref_cost >= best_cost) break;
    if (!valid(c)) continue;
    const double el = preferred_path_angle_rad + c.elevation_rad;
    const double yaw = Wrap(preferred_yaw_rad + c.heading_rad);
    const double cost = pref_cost + wt * (std::fabs(Wrap(yaw - own_yaw)) + wv * std::fabs(el - own_el));
    if (cost >= best_cost) continue;
    Evaluated& e = cand.emplace_back(evaluate(g, pref_cost));
    const bool dearer = e.cost >= best_cost;  // the convention's cost: it cannot win
    double m = kInf;
    bool blocked = false;
    bool inexact = false;  // a bound stood in for a positive margin
    for (std::size_t j = 0; j < n; ++j) {
      // Floor 0: a box obstacle whose sphere bound is positive does not block.
      m = std::min(m, lag_margin(probe[j], e.velocity_mps, e.lag_s, blocks, partial, 0.0, j == 0));
      inexact = inexact || used_bound;
      if (m <= 0.0) {
        std::rotate(probe.begin(), probe.begin() + static_cast<std::ptrdiff_t>(j),
                    probe.begin() + static_cast<std::ptrdiff_t>(j + 1));
        blocked = true;
        e.complete = j + 1 == n && !partial;
        break;
      }
    }
    e.margin_bound_m = m;
    if (!blocked && !dearer) {
      e.complete = !inexact;
      best_cost = e.cost;
      best = cand.size() - 1;
    }
  }
  if (best != kNone && config.heading_refinements > 0) {
    // A refined candidate wins if it is free and cheaper.
    const Evaluated centre = cand[best];
    refine(centre, [&](Evaluated e) -> const Evaluated& {
      if (e.cost >= best_cost) return cand[best];
      double m = kInf;
      bool inexact = false;
      for (std::size_t j = 0; j < n; ++j) {
        m = std::min(m, lag_margin(probe[j], e.velocity_mps, e.lag_s, blocks, partial, 0.0, j == 0));
        inexact = inexact || used_bound;
        if (m <= 0.0) return cand[best];
      }
      e.margin_bound_m = m;
      e.complete = !inexact;
      best_cost = e.cost;
      cand.push_back(e);
      best = cand.size() - 1;
      return cand[best];
    });
  }
  if (best != kNone) {
    if (!cand[best].complete) {
      // Free: its exact least margin (the bounds only showed it positive),
      // for the winner only.
      Evaluated& e = cand[best];
      const auto never = [](double) { return false; };
      double exact = kInf;
      for (std::size_t j = 0; j < n; ++j) {
        exact = std::min(exact, lag_margin(j, e.velocity_mps, e.lag_s, never, partial, exact));
      }
      e.margin_bound_m = exact;
      e.complete = true;
    }
    r.yaw_rad = cand[best].yaw_rad;
    r.path_angle_rad = cand[best].path_angle_rad;
    r.worst_margin_m = cand[best].margin_bound_m;
    return r;
  }

  // 2. Every candidate conflicts: the one whose worst margin (the deepest
  // predicted intrusion into any inflated safe sphere, over all obstacles)
  // is smallest wins; margins within kTie of the best go to the cheaper
  // candidate (at equal cost the first in grid order). Here scan 1 has
  // evaluated every valid candidate but the preferred: a candidate whose
  // bound from it is already below the best margin cannot win.
  r.blocked = true;
  // Every margin is then an intrusion: a candidate that breaks the passing
  // convention loses passing_rule_margin_m of its margin (with the default,
  // 1e6 m, it loses to every candidate that keeps the convention).
  const double rule_penalty_m = config.passing_rule_margin_m;
  std::vector<ConeObstacle> ungrown;
  if (config.blocked_choice == BlockedChoice::kMidpointClearance) {
    // The margins without the velocity box's growth: scan 1's are no bounds
    // of these, so every candidate is evaluated afresh.
    ungrown = obstacles;
    for (ConeObstacle& o : ungrown) {
      o.velocity_radius_mps = 0.0;
      o.velocity_half_mps.setZero();
    }
    margin_cones = &ungrown;
    set_up_before(ungrown);
    for (Evaluated& e : cand) {
      e.complete = false;
      e.margin_bound_m = kInf;
    }
    preferred_margin = kInf;
    for (std::size_t i = 0; i < n; ++i) {
      preferred_margin = std::min(
          preferred_margin, ConflictMarginWithLag(ungrown[i], own_velocity_mps, preferred, preferred_lag, horizon));
    }
  }
  // Every valid candidate in grid order: scan 1's entries and those it
  // skipped (the preferred, whose margin is computed above).
  std::vector<Evaluated> extra;
  std::vector<Evaluated*> all;
  all.reserve(cand.size() + 1);
  {
    std::size_t next = 0;  // into cand
    for (std::size_t g = 0; g < grid.size(); ++g) {
      if (next < cand.size() && cand[next].grid_index == g) {
        ++next;
        continue;
      }
      const CandidateOffset& c = grid[g];
      if (!valid(c)) continue;
      Evaluated fresh = evaluate(g, pref_cost_of(c));
      const auto same = [](double a, double b) { return a == b && std::signbit(a) == std::signbit(b); };
      if (same(fresh.yaw_rad, preferred_yaw_rad) && same(fresh.path_angle_rad, preferred_path_angle_rad)) {
        fresh.margin_bound_m = preferred_margin;  // the same velocity and lag: computed above
        fresh.complete = true;
      }
      extra.push_back(fresh);
    }
    std::size_t i = 0, j = 0;
    while (i < cand.size() || j < extra.size()) {
      if (j == extra.size() || (i < cand.size() && cand[i].grid_index < extra[j].grid_index)) {
        all.push_back(&cand[i++]);
      } else {
        all.push_back(&extra[j++]);
      }
    }
  }
  const auto score_of = [&](const Evaluated& e) { return e.margin_bound_m - (e.breaks_rule ? rule_penalty_m : 0.0); };
  // The candidate's exact margin, unless it `loses` first (then an upper
  // bound of it); either kept in the candidate. The obstacle that ended the
  // last such evaluation goes first: the minimum does not depend on the
  // order, and a loser is usually found at once.
  const auto settle = [&](Evaluated& e, const auto& loses) {
    if (e.complete) return;
    double m = e.margin_bound_m;
    for (std::size_t j = 0; j < n; ++j) {
      m = std::min(m, lag_margin(probe[j], e.velocity_mps, e.lag_s, loses, partial, m, j == 0));
      if (loses(m)) {
        std::rotate(probe.begin(), probe.begin() + static_cast<std::ptrdiff_t>(j),
                    probe.begin() + static_cast<std::ptrdiff_t>(j + 1));
        e.margin_bound_m = m;
        return;
      }
    }
    e.margin_bound_m = m;
    e.complete = true;
  };
  // The winner: of the candidates whose score (margin, less the convention's
  // penalty) is within kTie of the best score, the cheapest; at equal cost
  // the first in grid order. First the best score: from the candidate of the
  // highest bound (usually near the best), then each candidate whose bound
  // exceeds the best so far, settled against it (many candidates share the
  // best score, e.g. where it is set before the turn takes effect: each stops
  // at the obstacle that sets it). Then the contenders, whose bounds reach
  // the best score less kTie, in cost order: the first whose exact score
  // does is the winner.
  Evaluated* seed = all.front();
  for (Evaluated* e : all) {
    if (score_of(*e) > score_of(*seed)) seed = e;
  }
  const auto never = [](double) { return false; };
  settle(*seed, never);
  double best_score = score_of(*seed);
  for (Evaluated* e : all) {
    if (score_of(*e) <= best_score) continue;
    const double cut = best_score, pen = e->breaks_rule ? rule_penalty_m : 0.0;
    settle(*e, [cut, pen](double v) { return v - pen <= cut; });
    if (e->complete) best_score = score_of(*e);
  }
  const double cut = best_score - kTie;
  std::vector<Evaluated*> contenders;
  for (Evaluated* e : all) {
    if (score_of(*e) >= cut) contenders.push_back(e);
  }
  std::sort(contenders.begin(), contenders.end(), [](const Evaluated* a, const Evaluated* b) {
    return a->cost != b->cost ? a->cost < b->cost : a->grid_index < b->grid_index;
  });
  const Evaluated* winner = nullptr;
  for (Evaluated* e : contenders) {
    const double pen = e->breaks_rule ? rule_penalty_m : 0.0;
    settle(*e, [cut, pen](double v) { return v - pen < cut; });
    if (e->complete) {
      winner = e;
      break;
    }
  }
  if (winner == nullptr) winner = seed;  // only if a margin is NaN: every comparison fails
  if (config.heading_refinements > 0) {
    // A refined candidate wins if its score is higher by more than kTie, or
    // within kTie and it is cheaper.
    Evaluated refined = *winner;
    double refined_score = score_of(refined);
    refine(refined, [&](Evaluated e) -> const Evaluated& {
      // It must reach the best score less kTie if cheaper, else exceed it
      // by kTie: settled until it cannot (then it loses, whatever its rest).
      const double need = e.cost < refined.cost ? refined_score - kTie : refined_score + kTie;
      const double pen = e.breaks_rule ? rule_penalty_m : 0.0;
      settle(e, [need, pen](double v) { return v - pen < need; });
      if (!e.complete) return refined;
      const double sc = score_of(e);
      if (sc > refined_score + kTie || (sc >= refined_score - kTie && e.cost < refined.cost)) {
        refined = e;
        refined_score = sc;
      }
      return refined;
    });
    r.yaw_rad = refined.yaw_rad;
    r.path_angle_rad = refined.path_angle_rad;
    r.worst_margin_m = refined.margin_bound_m;
    return r;
  }
  r.yaw_rad = winner->yaw_rad;
  r.path_angle_rad = winner->path_angle_rad;
  r.worst_margin_m = winner->margin_bound_m;
  return r;
}

}  // namespace uavsim::core
