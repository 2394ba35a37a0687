// Free-heading resolution (core/free_heading.hpp): the conflict-cone test,
// overlapping cones, a fully blocked heading set, a head-on inside a ring,
// the interval inflation and the reciprocal share.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "core/dynamics.hpp"
#include "core/free_heading.hpp"
#include "core/rng.hpp"

namespace uavsim::core {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
const Eigen::Vector3d kEast(18, 0, 0);

ConeObstacle Obstacle(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double r_safe = 7.5) {
  ConeObstacle o;
  o.position_m = p;
  o.velocity_mps = v;
  o.safe_radius_m = r_safe;
  return o;
}

// 36 obstacles on a shell 12 m around the agent, all closing on it: every
// candidate direction conflicts. `grown`: velocity boxes of different radii.
std::vector<ConeObstacle> ClosingShell(bool grown) {
  std::vector<ConeObstacle> obs;
  for (int i = 0; i < 12; ++i) {
    for (int j = -1; j <= 1; ++j) {
      const Eigen::Vector3d dir = FlightDirection(0.5 * j, 2.0 * kPi * i / 12.0 + 0.1 * j);
      obs.push_back(Obstacle(12.0 * dir, -6.0 * dir + Eigen::Vector3d(0.5 * i, 0, 0)));
      if (grown) obs.back().velocity_radius_mps = 0.4 * i + 0.3 * (j + 1);
    }
  }
  return obs;
}

AvoidanceConfig FullResponsibility() {
  AvoidanceConfig c;
  c.responsibility = Responsibility::kFull;
  c.turn_model = TurnModel::kInstant;  // the brute-force checks below predict straight lines
  return c;
}

// Brute force: is velocity v free of every obstacle within the horizon?
bool Free(const std::vector<ConeObstacle>& obs, const Eigen::Vector3d& v, double horizon) {
  for (const ConeObstacle& o : obs) {
    if (FirstConflictTime(o, kEast, v, horizon) < kInf) return false;
  }
  return true;
}

TEST(FirstConflictTime, HeadOnEntersTheSafeSphereAtTheClosingTime) {
  const ConeObstacle o = Obstacle({100, 0, 0}, {-18, 0, 0});
  EXPECT_NEAR(FirstConflictTime(o, kEast, kEast, 10.0), (100.0 - 7.5) / 36.0, 1e-12);
  // Beyond the horizon: free.
  EXPECT_EQ(FirstConflictTime(o, kEast, kEast, 2.0), kInf);
  // Flying away from it: free.
  EXPECT_EQ(FirstConflictTime(Obstacle({100, 0, 0}, {18, 0, 0}), kEast, -kEast, 10.0), kInf);
}

TEST(FirstConflictTime, MissDistanceDecides) {
  // A parallel track 7 m to the side conflicts (r_safe 7.5), 8 m does not.
  EXPECT_LT(FirstConflictTime(Obstacle({100, 7, 0}, {-18, 0, 0}), kEast, kEast, 10.0), kInf);
  EXPECT_EQ(FirstConflictTime(Obstacle({100, 8, 0}, {-18, 0, 0}), kEast, kEast, 10.0), kInf);
}

TEST(FirstConflictTime, IntervalRadiiGrowTheCone) {
  // 8 m miss is free for points but not once the boxes' radii are counted:
  // a 1 m position radius, or a velocity radius that grows over 2.5 s.
  ConeObstacle o = Obstacle({100, 8, 0}, {-18, 0, 0});
  ASSERT_EQ(FirstConflictTime(o, kEast, kEast, 10.0), kInf);
  o.position_radius_m = 1.0;
  EXPECT_LT(FirstConflictTime(o, kEast, kEast, 10.0), kInf);
  o.position_radius_m = 0.0;
  o.velocity_radius_mps = 0.5;
  const double t = FirstConflictTime(o, kEast, kEast, 10.0);
  ASSERT_LT(t, kInf);
  // At the entry time the midpoint distance equals the grown radius.
  const Eigen::Vector3d q = o.position_m + (o.velocity_mps - kEast) * t;
  EXPECT_NEAR(q.norm(), 7.5 + 0.5 * t, 1e-9);
}

TEST(FirstConflictTime, InsideAndSeparatingIsFree) {
  const ConeObstacle o = Obstacle({5, 0, 0}, {0, 0, 0});
  EXPECT_EQ(FirstConflictTime(o, kEast, kEast, 10.0), 0.0);    // closing
  EXPECT_EQ(FirstConflictTime(o, kEast, -kEast, 10.0), kInf);  // leaving
}

TEST(FirstConflictTime, ReciprocalShareDoublesTheChange) {
  // With share 0.5 a 5 degree turn counts as the 10 degrees the pair makes
  // together (each takes half).
  ConeObstacle o = Obstacle({150, 0, 0}, {-18, 0, 0});
  const Eigen::Vector3d v10 = 18.0 * FlightDirection(0.0, -5.0 * kPi / 180.0);
  const double full = FirstConflictTime(o, kEast, v10, 10.0);
  o.share = 0.5;
  const double half = FirstConflictTime(o, kEast, v10, 10.0);
  EXPECT_LT(full, kInf);  // 5 degrees alone: not enough within 10 s
  EXPECT_EQ(half, kInf);  // 5 each: enough
}

TEST(CandidateGrid, PreferenceOrderIsDeterministicRightFirstLevelFirst) {
  AvoidanceConfig c;
  const std::vector<CandidateOffset> g = MakeCandidateGrid(c);
  ASSERT_GE(g.size(), 3u);
  EXPECT_EQ(g[0].heading_rad, 0.0);
  EXPECT_EQ(g[0].elevation_rad, 0.0);
  EXPECT_LT(g[1].heading_rad, 0.0);  // right first
  EXPECT_EQ(g[1].elevation_rad, 0.0);
  EXPECT_GT(g[2].heading_rad, 0.0);
  // 72 headings x 13 path-angle offsets (5 and 10 degree steps; offsets of
  // up to +-60 degrees so that +-30 degrees is covered from any preferred
  // path angle, those beyond +-30 degrees absolute are skipped when chosen).
  EXPECT_EQ(g.size(), 72u * 13u);
  // Ascending preference cost, path-angle changes weighted.
  const double w = c.vertical_cost_weight;
  for (std::size_t i = 1; i < g.size(); ++i) {
    EXPECT_LE(std::fabs(g[i - 1].heading_rad) + w * std::fabs(g[i - 1].elevation_rad),
              std::fabs(g[i].heading_rad) + w * std::fabs(g[i].elevation_rad) + 1e-12);
  }
}

TEST(ChooseFreeHeading, FreePreferredDirectionIsKept) {
  AvoidanceConfig c = FullResponsibility();
  const auto g = MakeCandidateGrid(c);
  const auto r = ChooseFreeHeading({Obstacle({100, 50, 0}, {-18, 0, 0})}, g, kEast, 18, 0.0, 0.0, c);
  EXPECT_TRUE(r.preferred_free);
  EXPECT_FALSE(r.blocked);
  EXPECT_EQ(r.yaw_rad, 0.0);
}

TEST(ChooseFreeHeading, OverlappingConesGiveTheNearestDirectionFreeOfTheirUnion) {
  // Three head-on threats whose cones overlap around the way-point direction
  // (east): straight ahead and 6 m either side. A greedy intersection of
  // per-obstacle sets has nothing sound to intersect here; the union of the
  // cones leaves free directions on both sides.
  AvoidanceConfig c = FullResponsibility();
  const auto g = MakeCandidateGrid(c);
  const std::vector<ConeObstacle> obs = {Obstacle({120, 0, 0}, {-18, 0, 0}), Obstacle({110, 6, 0}, {-18, 0, 0}),
                                         Obstacle({110, -6, 0}, {-18, 0, 0})};
  const auto r = ChooseFreeHeading(obs, g, kEast, 18, 0.0, 0.0, c);
  ASSERT_FALSE(r.preferred_free);
  EXPECT_EQ(r.blocking.size(), 3u);
  ASSERT_FALSE(r.blocked);
  const Eigen::Vector3d chosen = 18.0 * FlightDirection(r.path_angle_rad, r.yaw_rad);
  EXPECT_TRUE(Free(obs, chosen, c.cone_horizon_s));
  // Each cone alone would allow a smaller change; the union needs more.
  for (const ConeObstacle& o : obs) {
    const auto single = ChooseFreeHeading({o}, g, kEast, 18, 0.0, 0.0, c);
    EXPECT_LE(std::fabs(single.yaw_rad) + std::fabs(single.path_angle_rad),
              std::fabs(r.yaw_rad) + std::fabs(r.path_angle_rad) + 1e-12);
  }
  // And no candidate earlier in preference order is free.
  for (const CandidateOffset& k : g) {
    if (std::fabs(k.heading_rad - r.yaw_rad) < 1e-12 && std::fabs(k.elevation_rad - r.path_angle_rad) < 1e-12) break;
    EXPECT_FALSE(Free(obs, 18.0 * FlightDirection(k.elevation_rad, k.heading_rad), c.cone_horizon_s));
  }
}

TEST(ChooseFreeHeading, FullyBlockedSetTakesTheLargestMargin) {
  // Obstacles on a shell 12 m around the agent, all closing on it: every
  // candidate direction conflicts. The choice must be the candidate whose
  // worst margin (deepest predicted intrusion) is least deep, checked by
  // brute force over the grid.
  AvoidanceConfig c = FullResponsibility();
  const auto g = MakeCandidateGrid(c);
  const std::vector<ConeObstacle> obs = ClosingShell(false);
  const auto r = ChooseFreeHeading(obs, g, kEast, 18, 0.0, 0.0, c);
  ASSERT_FALSE(r.preferred_free);
  ASSERT_TRUE(r.blocked);
  double best = -kInf;
  for (const CandidateOffset& k : g) {
    if (std::fabs(k.elevation_rad) > c.max_elevation_rad + 1e-9) continue;
    const Eigen::Vector3d v = 18.0 * FlightDirection(k.elevation_rad, k.heading_rad);
    double m = kInf;
    for (const ConeObstacle& o : obs) m = std::min(m, ConflictMargin(o, kEast, v, c.cone_horizon_s));
    ASSERT_LE(m, 0.0) << "a free candidate exists: the geometry does not block everything";
    best = std::max(best, m);
  }
  EXPECT_NEAR(r.worst_margin_m, best, 1e-9);
  // The chosen direction's margin is what the result says.
  const Eigen::Vector3d chosen = 18.0 * FlightDirection(r.path_angle_rad, r.yaw_rad);
  double m = kInf;
  for (const ConeObstacle& o : obs) m = std::min(m, ConflictMargin(o, kEast, chosen, c.cone_horizon_s));
  EXPECT_NEAR(m, r.worst_margin_m, 1e-9);
}

TEST(ChooseFreeHeading, HeadingRefinementsFindTheFinerGridsFreeHeading) {
  // Level candidates only, one head-on threat ahead: the free headings are
  // those outside one cone, so the cheapest free heading of a grid k times
  // finer is the coarse choice refined k times (halving the step each time).
  AvoidanceConfig c = FullResponsibility();
  c.elevation_step_rad = 0.0;
  const std::vector<ConeObstacle> obs = {Obstacle({150, 0.3, 0}, {-18, 0, 0})};
  const auto coarse = ChooseFreeHeading(obs, MakeCandidateGrid(c), kEast, 18, 0.0, 0.0, c);
  ASSERT_FALSE(coarse.preferred_free);
  ASSERT_FALSE(coarse.blocked);
  for (int k = 1; k <= 3; ++k) {
    AvoidanceConfig refined = c;
    refined.heading_refinements = k;
    AvoidanceConfig fine = c;
    fine.heading_step_rad = c.heading_step_rad / (1 << k);
    const auto r = ChooseFreeHeading(obs, MakeCandidateGrid(refined), kEast, 18, 0.0, 0.0, refined);
    const auto f = ChooseFreeHeading(obs, MakeCandidateGrid(fine), kEast, 18, 0.0, 0.0, fine);
    EXPECT_FALSE(r.blocked) << k;
    EXPECT_NEAR(r.yaw_rad, f.yaw_rad, 1e-12) << k;
    EXPECT_LT(std::fabs(r.yaw_rad), std::fabs(coarse.yaw_rad)) << k;
    EXPECT_TRUE(Free(obs, 18.0 * FlightDirection(r.path_angle_rad, r.yaw_rad), c.cone_horizon_s)) << k;
  }
}

TEST(ChooseFreeHeading, HeadingRefinementsNeverLowerTheBlockedMargin) {
  // Every candidate blocked: the refined choice's margin is at least the
  // grid's, it is the margin of the direction chosen, and that direction is
  // the grid's choice moved by a sum of halved steps.
  AvoidanceConfig c = FullResponsibility();
  const std::vector<ConeObstacle> obs = ClosingShell(true);
  const auto grid_choice = ChooseFreeHeading(obs, MakeCandidateGrid(c), kEast, 18, 0.0, 0.0, c);
  ASSERT_TRUE(grid_choice.blocked);
  bool moved = false;
  for (int k = 1; k <= 3; ++k) {
    AvoidanceConfig refined = c;
    refined.heading_refinements = k;
    const auto r = ChooseFreeHeading(obs, MakeCandidateGrid(refined), kEast, 18, 0.0, 0.0, refined);
    ASSERT_TRUE(r.blocked) << k;
    EXPECT_GE(r.worst_margin_m, grid_choice.worst_margin_m - 1e-9) << k;
    EXPECT_EQ(r.path_angle_rad, grid_choice.path_angle_rad) << k;
    const double steps = (r.yaw_rad - grid_choice.yaw_rad) / (c.heading_step_rad / (1 << k));
    EXPECT_NEAR(steps, std::round(steps), 1e-6) << k;
    EXPECT_LT(std::fabs(r.yaw_rad - grid_choice.yaw_rad), c.heading_step_rad) << k;
    moved = moved || r.yaw_rad != grid_choice.yaw_rad;
    const Eigen::Vector3d chosen = 18.0 * FlightDirection(r.path_angle_rad, r.yaw_rad);
    double m = kInf;
    for (const ConeObstacle& o : obs) m = std::min(m, ConflictMargin(o, kEast, chosen, c.cone_horizon_s));
    EXPECT_NEAR(m, r.worst_margin_m, 1e-9) << k;
  }
  EXPECT_TRUE(moved) << "no refinement moved the choice: the geometry does not exercise it";
}

TEST(ConflictMargin, IsTheMinimumOverTheHorizonOfDistanceMinusGrownRadius) {
  // Brute force over t on a fine grid, for a few geometries with and
  // without interval radii: the closed form is the minimum (never above
  // a sample, and within the grid's resolution of the best one).
  const std::vector<ConeObstacle> cases = {Obstacle({100, 7, 0}, {-18, 0, 0}), Obstacle({100, 30, 5}, {-10, -8, 0}),
                                           Obstacle({40, -20, 3}, {5, 12, -1}), Obstacle({5, 0, 0}, {0, 0, 0}),
                                           Obstacle({150, 0, 0}, {18, 0, 0})};
  for (ConeObstacle o : cases) {
    for (double rho_v : {0.0, 0.7, 30.0}) {
      o.position_radius_m = 1.2;
      o.velocity_radius_mps = rho_v;
      const double m = ConflictMargin(o, kEast, kEast, 10.0);
      double brute = kInf;
      for (int k = 0; k <= 100000; ++k) {
        const double t = 10.0 * k / 100000.0;
        const Eigen::Vector3d q = o.position_m + (o.velocity_mps - kEast) * t;
        brute = std::min(brute, q.norm() - (o.safe_radius_m + 1.2 + rho_v * t));
      }
      EXPECT_LE(m, brute + 1e-9);
      EXPECT_NEAR(m, brute, 1e-3);
      // Free by the margin exactly when FirstConflictTime finds no entry
      // (outside the sphere; inside, a separating pair is "free" there).
      if (o.position_m.norm() > o.safe_radius_m + 1.2) {
        EXPECT_EQ(m > 0.0, FirstConflictTime(o, kEast, kEast, 10.0) == kInf);
      }
    }
  }
}

TEST(ConflictMargin, GrowthLimitStopsTheVelocityBoxGrowthThere) {
  // AvoidanceConfig::cone_growth_limit_s: the safe radius grows with rho_v
  // up to the limit L, then stays. Brute force over t, with and without a
  // turn lag (the agent flies its current velocity for the lag, then the
  // candidate); a limit at or beyond the horizon gives the unlimited bits,
  // and a limit only ever raises the margin.
  const std::vector<ConeObstacle> cases = {Obstacle({100, 7, 0}, {-18, 0, 0}), Obstacle({100, 30, 5}, {-10, -8, 0}),
                                           Obstacle({40, -20, 3}, {5, 12, -1}), Obstacle({5, 0, 0}, {0, 0, 0}),
                                           Obstacle({60, 10, 0}, {-18, 0, 0})};
  const Eigen::Vector3d candidate = 18.0 * FlightDirection(0.1, 0.4);
  for (ConeObstacle o : cases) {
    o.position_radius_m = 1.2;
    o.velocity_radius_mps = 7.5;
    const ConeObstacle unlimited = o;
    for (double limit : {0.0, 0.8, 2.5, 6.0, 10.0, 25.0}) {
      o.growth_limit_s = limit;
      for (double lag : {0.0, 1.3}) {
        const double m = ConflictMarginWithLag(o, kEast, candidate, lag, 10.0);
        double brute = kInf;
        for (int k = 0; k <= 100000; ++k) {
          const double t = 10.0 * k / 100000.0;
          const Eigen::Vector3d q = o.position_m + (o.velocity_mps - kEast) * std::min(t, lag) +
                                    (o.velocity_mps - candidate) * std::max(0.0, t - lag);
          brute = std::min(brute, q.norm() - (o.safe_radius_m + 1.2 + 7.5 * std::min(t, limit)));
        }
        EXPECT_LE(m, brute + 1e-9) << "limit " << limit << " lag " << lag;
        EXPECT_NEAR(m, brute, 1e-3) << "limit " << limit << " lag " << lag;
        const double m_unlimited = ConflictMarginWithLag(unlimited, kEast, candidate, lag, 10.0);
        if (limit >= 10.0) {
          EXPECT_EQ(m, m_unlimited);
        } else {
          EXPECT_GE(m, m_unlimited);
        }
      }
    }
  }
}

// The signed distance from the origin to the box with midpoint m and
// per-axis radii h, by its definition (nearest point outside, nearest face
// inside): independent of the closed form in core/free_heading.cpp.
double BoxSignedDistance(const Eigen::Vector3d& m, const Eigen::Vector3d& h) {
  Eigen::Vector3d nearest;
  bool inside = true;
  double depth = kInf;
  for (int i = 0; i < 3; ++i) {
    nearest[i] = std::clamp(0.0, m[i] - h[i], m[i] + h[i]);
    if (nearest[i] != 0.0) inside = false;
    depth = std::min(depth, std::min(0.0 - (m[i] - h[i]), (m[i] + h[i]) - 0.0));
  }
  return inside ? -depth : nearest.norm();
}

TEST(ConflictMargin, BoxFormIsTheExactMinimumOverTheBoxesAndNeverBelowTheSphereForm) {
  // ConeUncertainty::kBox: the margin is min over t of the signed distance
  // from the origin to the box {s + u t} minus R. Against brute force on
  // random obstacles (with and without a turn lag and a growth limit): it is
  // at most every sampled member's distance minus R (sound: sampled points
  // of [S] and [v_b], the corners included, and times), equal to the
  // minimum over a fine time grid of the box's signed distance (exact, to
  // the grid's resolution), and at least the circumscribed spheres' margin.
  Rng rng(777);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.Uniform(); };
  int inside = 0, free = 0, blocked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    ConeObstacle o = Obstacle({uniform(-120, 120), uniform(-120, 120), uniform(-15, 15)},
                              18.0 * FlightDirection(uniform(-0.3, 0.3), uniform(-kPi, kPi)), uniform(5.0, 8.0));
    if (trial % 10 == 0) o.position_m = Eigen::Vector3d(uniform(-6, 6), uniform(-6, 6), uniform(-3, 3));
    o.box = true;
    o.position_half_m = Eigen::Vector3d(uniform(0.1, 1.5), uniform(0.1, 1.5), uniform(0.1, 1.5));
    o.velocity_half_mps = Eigen::Vector3d(uniform(0.0, 5.0), uniform(0.0, 5.0), uniform(0.0, 5.0));
    if (trial % 7 == 3) o.velocity_half_mps.y() = 0.0;
    o.position_radius_m = o.position_half_m.norm();
    o.velocity_radius_mps = o.velocity_half_mps.norm();
    if (trial % 3 == 2) o.share = uniform(0.3, 0.7);
    const double limit = trial % 4 == 1 ? uniform(0.5, 8.0) : kInf;
    o.growth_limit_s = limit;
    const double lag = trial % 2 ? uniform(0.2, 2.0) : 0.0;
    const Eigen::Vector3d own = kEast;
    const Eigen::Vector3d cand = 18.0 * FlightDirection(uniform(-0.4, 0.4), uniform(-kPi, kPi));
    const double horizon = 10.0;
    const double m = ConflictMarginWithLag(o, own, cand, lag, horizon);
    // The relative velocity of the midpoints before and after the lag (the
    // Eq. 10 share and the vertical rule as in EffectiveVelocity).
    const double share = o.share;
    Eigen::Vector3d v_eff = own + (cand - own) / share;
    if ((cand - own).z() * o.position_m.z() >= 0.0) v_eff.z() = cand.z();
    const Eigen::Vector3d u1 = o.velocity_mps - own, u2 = o.velocity_mps - v_eff;
    const double L = std::min(lag, horizon);
    const auto mid_at = [&](double t) { return o.position_m + u1 * std::min(t, L) + u2 * std::max(0.0, t - L); };
    const auto half_at = [&](double t) {
      return Eigen::Vector3d(o.position_half_m + o.velocity_half_mps * std::min(t, limit));
    };
    // Exact to the grid: the box's signed distance on 20001 times, then on a
    // grid 40000 times finer about its least value.
    const auto at = [&](double t) { return BoxSignedDistance(mid_at(t), half_at(t)) - o.safe_radius_m; };
    double grid_min = kInf, grid_t = 0.0;
    for (int k = 0; k <= 20000; ++k) {
      const double t = horizon * k / 20000.0;
      if (at(t) < grid_min) grid_min = at(t), grid_t = t;
    }
    // Refined around the grid's minimum (convex on each side of the lag).
    for (int k = -20000; k <= 20000; ++k) {
      const double t = std::clamp(grid_t + 1e-3 * k / 20000.0, 0.0, horizon);
      grid_min = std::min(grid_min, at(t));
    }
    EXPECT_LE(m, grid_min + 1e-9) << "trial " << trial;
    EXPECT_NEAR(m, grid_min, 1e-5) << "trial " << trial;
    // Sound: members of the boxes (corners and random points; one velocity
    // member held over the whole horizon) never come closer than m + R.
    for (int k = 0; k < 64; ++k) {
      Eigen::Vector3d ds, dv;
      for (int i = 0; i < 3; ++i) {
        ds[i] = k < 8 ? ((k >> i) & 1 ? 1.0 : -1.0) : uniform(-1.0, 1.0);
        dv[i] = k < 8 ? ((k >> ((i + 1) % 3)) & 1 ? 1.0 : -1.0) : uniform(-1.0, 1.0);
      }
      for (int j = 0; j <= 200; ++j) {
        const double t = horizon * j / 200.0;
        const Eigen::Vector3d q =
            mid_at(t) + o.position_half_m.cwiseProduct(ds) + o.velocity_half_mps.cwiseProduct(dv) * std::min(t, limit);
        EXPECT_LE(m, q.norm() - o.safe_radius_m + 1e-9) << "trial " << trial;
      }
    }
    // Never more conservative than the circumscribed spheres.
    ConeObstacle sphere = o;
    sphere.box = false;
    EXPECT_GE(m, ConflictMarginWithLag(sphere, own, cand, lag, horizon) - 1e-9) << "trial " << trial;
    (m < -o.safe_radius_m ? inside : m > 0.0 ? free : blocked)++;
  }
  // Inside the box, free and blocked cases all occur.
  EXPECT_GT(inside, 5);
  EXPECT_GT(free, 20);
  EXPECT_GT(blocked, 20);
}

TEST(ConflictMargin, BoxFormIgnoresUncertaintyThatDoesNotChangeTheMissDistance) {
  // A pass 9 m abeam with the velocity box wide along the line of sight
  // only (3 m/s): every member of the boxes passes 9 m - 0.5 m abeam, so the
  // box form leaves it free (margin 9 - 0.5 - 7.5 = 1 m), while the
  // circumscribed sphere grows by 3 m/s over the 2.8 s to the pass and blocks.
  ConeObstacle o = Obstacle({100, 9, 0}, {-18, 0, 0});
  o.position_half_m = Eigen::Vector3d(0.5, 0.5, 0.5);
  o.velocity_half_mps = Eigen::Vector3d(3.0, 0.0, 0.0);
  o.position_radius_m = o.position_half_m.norm();
  o.velocity_radius_mps = 3.0;
  EXPECT_LT(ConflictMargin(o, kEast, kEast, 10.0), 0.0);
  o.box = true;
  EXPECT_NEAR(ConflictMargin(o, kEast, kEast, 10.0), 1.0, 1e-12);
  // The same width across the line of sight moves the pass: blocked again.
  o.velocity_half_mps = Eigen::Vector3d(0.0, 3.0, 0.0);
  EXPECT_LT(ConflictMargin(o, kEast, kEast, 10.0), 0.0);
}

TEST(ConflictMargin, VerticalChangeIsSharedOnlyAwayFromTheObstacle) {
  // A co-altitude head-on pair with the obstacle 1 m above: a descent (away
  // from it) counts twice under a 0.5 share, a climb (toward it) once, so
  // the two agents, each seeing the other on the opposite side, do not both
  // climb.
  ConeObstacle o = Obstacle({150, 0, 1}, {-18, 0, 0});
  o.share = 0.5;
  const Eigen::Vector3d down = 18.0 * FlightDirection(-0.05, 0.0), up = 18.0 * FlightDirection(0.05, 0.0);
  ConeObstacle full = o;
  full.share = 1.0;
  // Down: the reciprocal margin is larger than the full-responsibility one.
  EXPECT_GT(ConflictMargin(o, kEast, down, 10.0), ConflictMargin(full, kEast, down, 10.0) + 1.0);
  // Up: as with full responsibility, but for the horizontal part of the
  // change (cos 0.05: millimetres here), which is still shared.
  EXPECT_NEAR(ConflictMargin(o, kEast, up, 10.0), ConflictMargin(full, kEast, up, 10.0), 0.01);
  // And mirrored: the obstacle below makes the climb the shared one.
  ConeObstacle below = o;
  below.position_m.z() = -1.0;
  ConeObstacle below_full = below;
  below_full.share = 1.0;
  EXPECT_GT(ConflictMargin(below, kEast, up, 10.0), ConflictMargin(below_full, kEast, up, 10.0) + 1.0);
  EXPECT_NEAR(ConflictMargin(below, kEast, down, 10.0), ConflictMargin(below_full, kEast, down, 10.0), 0.01);
}

TEST(ChooseFreeHeading, CommitmentKeepsTheSideAlreadyTaken) {
  // A symmetric threat dead ahead of the way-point direction: at rest the
  // rule of the air picks the right; an agent already turned 20 degrees to
  // the left keeps the left (turn_cost_weight), and with no commitment it
  // would cross back to the right.
  AvoidanceConfig c = FullResponsibility();
  c.max_elevation_rad = 0.0;  // level candidates only: the side is the question
  const auto g = MakeCandidateGrid(c);
  const std::vector<ConeObstacle> obs = {Obstacle({120, 0, 0}, {-18, 0, 0})};
  const auto level = ChooseFreeHeading(obs, g, kEast, 18, 0.0, 0.0, c);
  ASSERT_FALSE(level.preferred_free);
  EXPECT_LT(level.yaw_rad, 0.0);
  const Eigen::Vector3d left = 18.0 * FlightDirection(0.0, 20.0 * kPi / 180.0);
  const auto kept = ChooseFreeHeading(obs, g, left, 18, 0.0, 0.0, c);
  ASSERT_FALSE(kept.preferred_free);
  EXPECT_GT(kept.yaw_rad, 0.0);
  c.turn_cost_weight = 0.0;
  const auto flipped = ChooseFreeHeading(obs, g, left, 18, 0.0, 0.0, c);
  EXPECT_LT(flipped.yaw_rad, 0.0);
}

TEST(ChooseFreeHeading, HeadOnInsideARingTurnsRightAndStaysClearOfTheRing) {
  // The agent flies east through the centre of a ring of 8 agents that all
  // converge on the centre; the one straight ahead is head-on. The symmetric
  // geometry must resolve to the right, free of every cone.
  AvoidanceConfig c;
  c.resolution = MultiObstacleResolution::kFreeHeading;  // reciprocal responsibility
  c.turn_model = TurnModel::kInstant;
  const auto g = MakeCandidateGrid(c);
  std::vector<ConeObstacle> obs;
  for (int i = 0; i < 8; ++i) {
    const double a = 2.0 * kPi * i / 8.0;
    const Eigen::Vector3d p(150.0 * std::cos(a), 150.0 * std::sin(a), 0.0);
    if (i == 4) continue;  // the agent's own start (west)
    ConeObstacle o = Obstacle(p, -18.0 * p.normalized());
    o.share = 0.5;
    obs.push_back(o);
  }
  const auto r = ChooseFreeHeading(obs, g, kEast, 18, 0.0, 0.0, c);
  ASSERT_FALSE(r.preferred_free);
  ASSERT_FALSE(r.blocked);
  EXPECT_LE(r.yaw_rad, 0.0);  // right or level (climb/descent), never left first
  const Eigen::Vector3d chosen = 18.0 * FlightDirection(r.path_angle_rad, r.yaw_rad);
  for (const ConeObstacle& o : obs) EXPECT_EQ(FirstConflictTime(o, kEast, chosen, c.cone_horizon_s), kInf);
}

TEST(ChooseFreeHeading, SymmetricHeadOnPairBothGoToTheirOwnRight) {
  AvoidanceConfig c;
  const auto g = MakeCandidateGrid(c);
  ConeObstacle b = Obstacle({150, 0, 0}, -kEast);
  b.share = 0.5;
  const auto ra = ChooseFreeHeading({b}, g, kEast, 18, 0.0, 0.0, c);
  ConeObstacle a = Obstacle({-150, 0, 0}, kEast);
  a.share = 0.5;
  const auto rb = ChooseFreeHeading({a}, g, -kEast, 18, kPi, 0.0, c);
  ASSERT_FALSE(ra.preferred_free);
  ASSERT_FALSE(rb.preferred_free);
  EXPECT_LT(ra.yaw_rad, 0.0);                   // east-bound turns south (its right)
  EXPECT_LT(WrapAngle(rb.yaw_rad - kPi), 0.0);  // west-bound turns north (its right)
  EXPECT_EQ(ra.path_angle_rad, 0.0);
}

TEST(ChooseFreeHeading, ChoiceIsTheRulesOverEveryCandidateOnRandomDenseSets) {
  // Against the rule evaluated by brute force over the whole grid (each
  // candidate's exact margin against every obstacle, its cost and turn lag
  // as the header defines them), on random dense sets with the default
  // options (box cones, reciprocal shares, the turn lag): if a candidate is
  // free, the chosen one is free and none is cheaper; if none is, the chosen
  // one's margin is within 1e-9 of the best and no candidate within it is
  // cheaper. So the bounds, probes and pruning that spare most margins
  // change nothing.
  const AvoidanceConfig c;
  const TurnLimits limits;
  const auto g = MakeCandidateGrid(c);
  Rng rng(4242);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.Uniform(); };
  int free_sets = 0, blocked_sets = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Eigen::Vector3d own = 18.0 * FlightDirection(uniform(-0.3, 0.3), uniform(-kPi, kPi));
    const double pref_yaw = uniform(-kPi, kPi), pref_el = uniform(-0.4, 0.4);
    const int n = 2 + static_cast<int>(uniform(0.0, 30.0));
    const double spread = trial % 3 == 0 ? 25.0 : 120.0;  // every third: a closing crowd
    std::vector<ConeObstacle> obs;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p(uniform(-spread, spread), uniform(-spread, spread), uniform(-20, 20));
      const Eigen::Vector3d aim(uniform(-10, 10), uniform(-10, 10), uniform(-3, 3));
      ConeObstacle o = Obstacle(p, 18.0 * (aim - p).normalized(), uniform(5.0, 8.0));
      o.box = true;
      o.position_half_m = Eigen::Vector3d(uniform(0.1, 2.0), uniform(0.1, 2.0), uniform(0.1, 2.0));
      o.velocity_half_mps = Eigen::Vector3d(uniform(0.0, 3.0), uniform(0.0, 3.0), uniform(0.0, 3.0));
      o.position_radius_m = o.position_half_m.norm();
      o.velocity_radius_mps = o.velocity_half_mps.norm();
      o.share = uniform(0.3, 0.7);
      obs.push_back(o);
    }
    const FreeHeadingResult r = ChooseFreeHeading(obs, g, own, 18.0, pref_yaw, pref_el, c, limits);
    if (r.preferred_free) continue;
    const double own_yaw = std::atan2(own.y(), own.x());
    const double own_el = std::atan2(own.z(), std::hypot(own.x(), own.y()));
    struct Scored {
      double yaw, el, margin, cost;
    };
    std::vector<Scored> all;
    for (const CandidateOffset& k : g) {
      const double el = pref_el + k.elevation_rad;
      if (std::fabs(el) > c.max_elevation_rad + 1e-9 && k.elevation_rad != 0.0) continue;
      const double yaw = WrapAngle(pref_yaw + k.heading_rad);
      const double dy = std::fabs(WrapAngle(yaw - own_yaw)), de = std::fabs(el - own_el);
      const double lag = std::max(std::sqrt(dy / limits.yaw_accel_radps2), std::sqrt(de / limits.pitch_accel_radps2));
      const Eigen::Vector3d v = 18.0 * FlightDirection(el, yaw);
      double m = kInf;
      for (const ConeObstacle& o : obs) m = std::min(m, ConflictMarginWithLag(o, own, v, lag, c.cone_horizon_s));
      const double cost = std::fabs(k.heading_rad) + std::fabs(k.elevation_rad) + dy + de;
      all.push_back({yaw, el, m, cost});
    }
    const auto chosen = std::find_if(all.begin(), all.end(), [&](const Scored& x) {
      return std::fabs(WrapAngle(x.yaw - r.yaw_rad)) < 1e-12 && std::fabs(x.el - r.path_angle_rad) < 1e-12;
    });
    ASSERT_NE(chosen, all.end()) << "trial " << trial;
    EXPECT_NEAR(r.worst_margin_m, chosen->margin, 1e-9) << "trial " << trial;
    double best = -kInf;
    for (const Scored& x : all) best = std::max(best, x.margin);
    if (best > 0.0) {
      ++free_sets;
      EXPECT_FALSE(r.blocked);
      EXPECT_GT(chosen->margin, 0.0) << "trial " << trial;
      for (const Scored& x : all) {
        if (x.margin > 0.0) {
          EXPECT_GE(x.cost, chosen->cost - 1e-12) << "trial " << trial;
        }
      }
    } else {
      ++blocked_sets;
      EXPECT_TRUE(r.blocked);
      EXPECT_GE(chosen->margin, best - 1e-9) << "trial " << trial;
      for (const Scored& x : all) {
        if (x.margin >= best - 1e-9) {
          EXPECT_GE(x.cost, chosen->cost - 1e-12) << "trial " << trial;
        }
      }
    }
  }
  // Both branches were exercised.
  EXPECT_GE(free_sets, 20);
  EXPECT_GE(blocked_sets, 10);
}

// z of S x (v_b - v_a): > 0 if the pair's relative motion circles
// counter-clockwise seen from above.
double Circulation(const ConeObstacle& o, const Eigen::Vector3d& own) {
  const Eigen::Vector3d u = o.velocity_mps - own;
  return o.position_m.x() * u.y() - o.position_m.y() * u.x();
}

TEST(ChooseFreeHeading, PassingRuleMakesBothAgentsOfAHeadOnPairTurnRight) {
  // A flies east, B west, B offset 1.5 m to A's right (so A to B's right):
  // left is each one's shorter way round, and both take it (the mirror of
  // "both turn right", a consistent pair too). With the counter-clockwise
  // rule both turn right instead, each computing the same circulation sign:
  // in the free scan (far, exact boxes, with a cost on breaking the rule)
  // and when every candidate is blocked (near, a wide velocity box). The
  // pair's circulation with both choices flown has the rule's sign.
  for (const bool near : {false, true}) {
    const double range = near ? 45.0 : 150.0, off = near ? 1.5 : 6.0;
    ConeObstacle b = Obstacle({range, -off, 0}, -kEast);
    ConeObstacle a = Obstacle({-range, off, 0}, kEast);
    for (ConeObstacle* o : {&a, &b}) {
      o->share = 0.5;
      o->velocity_radius_mps = near ? 7.5 : 0.0;
    }
    for (const bool rule : {false, true}) {
      AvoidanceConfig c;
      c.vertical_cost_weight = 4.0;  // keep the pair level: the lateral side is the question
      if (rule) {
        c.passing_rule = PassingRule::kCounterClockwise;
        c.passing_rule_cost_rad = kPi;
        c.passing_rule_angle_rad = 0.75 * kPi;
      }
      const auto g = MakeCandidateGrid(c);
      const auto ra = ChooseFreeHeading({b}, g, kEast, 18, 0.0, 0.0, c);
      const auto rb = ChooseFreeHeading({a}, g, -kEast, 18, kPi, 0.0, c);
      ASSERT_FALSE(ra.preferred_free);
      ASSERT_FALSE(rb.preferred_free);
      EXPECT_EQ(ra.blocked, near) << "near " << near << " rule " << rule;
      EXPECT_EQ(rb.blocked, near) << "near " << near << " rule " << rule;
      const double turn_a = ra.yaw_rad, turn_b = WrapAngle(rb.yaw_rad - kPi);
      const Eigen::Vector3d va = 18.0 * FlightDirection(ra.path_angle_rad, ra.yaw_rad);
      const Eigen::Vector3d vb = 18.0 * FlightDirection(rb.path_angle_rad, rb.yaw_rad);
      // The pair's circulation with both agents flying their choices.
      ConeObstacle b_flown = b;
      b_flown.velocity_mps = vb;
      const double la = Circulation(b_flown, va);
      if (rule) {
        EXPECT_LT(turn_a, 0.0) << "near " << near << ": east-bound turns south (its right)";
        EXPECT_LT(turn_b, 0.0) << "near " << near << ": west-bound turns north (its right)";
        EXPECT_GT(la, 0.0);
      } else {
        EXPECT_GT(turn_a, 0.0) << "near " << near << ": without the rule the shorter way, left";
        EXPECT_GT(turn_b, 0.0) << "near " << near;
        EXPECT_LT(la, 0.0);
      }
    }
  }
}

TEST(ChooseFreeHeading, MidpointClearanceTakesTheLargestMarginWithoutTheVelocityBoxGrowth) {
  // The fully blocked shell of FullyBlockedSetTakesTheLargestMargin, the
  // velocity boxes of its obstacles 0-5 m/s wide: with
  // BlockedChoice::kMidpointClearance the choice is the candidate whose worst
  // margin without the velocity boxes' growth is largest (brute force over
  // the grid), and the result reports that margin.
  AvoidanceConfig c = FullResponsibility();
  c.blocked_choice = BlockedChoice::kMidpointClearance;
  const auto g = MakeCandidateGrid(c);
  const std::vector<ConeObstacle> obs = ClosingShell(true);
  const auto r = ChooseFreeHeading(obs, g, kEast, 18, 0.0, 0.0, c);
  ASSERT_FALSE(r.preferred_free);
  ASSERT_TRUE(r.blocked);
  const auto ungrown_margin = [&](const Eigen::Vector3d& v) {
    double m = kInf;
    for (ConeObstacle o : obs) {
      o.velocity_radius_mps = 0.0;
      m = std::min(m, ConflictMargin(o, kEast, v, c.cone_horizon_s));
    }
    return m;
  };
  double best = -kInf;
  for (const CandidateOffset& k : g) {
    if (std::fabs(k.elevation_rad) > c.max_elevation_rad + 1e-9) continue;
    best = std::max(best, ungrown_margin(18.0 * FlightDirection(k.elevation_rad, k.heading_rad)));
  }
  EXPECT_NEAR(r.worst_margin_m, best, 1e-9);
  EXPECT_NEAR(ungrown_margin(18.0 * FlightDirection(r.path_angle_rad, r.yaw_rad)), best, 1e-9);
  // The least intrusion with the growth is another measure here.
  c.blocked_choice = BlockedChoice::kLeastIntrusion;
  const auto grown = ChooseFreeHeading(obs, g, kEast, 18, 0.0, 0.0, c);
  EXPECT_LT(grown.worst_margin_m, r.worst_margin_m);
}

// The plain scan ChooseFreeHeading is an optimisation of (its algorithm
// before the step-cost work of issue 12): every candidate in grid order, its
// margin over every obstacle, the cheapest free one, else the largest
// margin. The optimised scans must give the same command bit for bit.
FreeHeadingResult ReferenceChoice(const std::vector<ConeObstacle>& obs, const std::vector<CandidateOffset>& grid,
                                  const Eigen::Vector3d& own, double speed, double pref_yaw, double pref_el,
                                  const AvoidanceConfig& c, const TurnLimits& limits) {
  FreeHeadingResult r;
  r.yaw_rad = pref_yaw;
  r.path_angle_rad = pref_el;
  if (obs.empty()) return r;
  const bool lagged = c.turn_model == TurnModel::kAccelLimited;
  const double own_yaw = std::atan2(own.y(), own.x());
  const double own_el = std::atan2(own.z(), std::hypot(own.x(), own.y()));
  const auto lag_for = [&](double yaw, double el) {
    if (!lagged || own.norm() < 1e-9) return 0.0;
    const double dy = std::fabs(WrapAngle(yaw - own_yaw)), de = std::fabs(el - own_el);
    return std::max(std::sqrt(dy / limits.yaw_accel_radps2), std::sqrt(de / limits.pitch_accel_radps2));
  };
  const auto margin_against = [&](const std::vector<ConeObstacle>& against, const Eigen::Vector3d& v, double lag) {
    double m = kInf;
    for (const ConeObstacle& o : against) m = std::min(m, ConflictMarginWithLag(o, own, v, lag, c.cone_horizon_s));
    return m;
  };
  const auto margin = [&](const Eigen::Vector3d& v, double lag) { return margin_against(obs, v, lag); };
  const double wv = c.vertical_cost_weight, wt = c.turn_cost_weight;
  const Eigen::Vector3d pref_v = speed * FlightDirection(pref_el, pref_yaw);
  const double pm = margin(pref_v, lag_for(pref_yaw, pref_el));
  r.worst_margin_m = pm;
  if (pm > 0.0) return r;
  r.preferred_free = false;
  // The passing convention: the obstacles blocking the preferred direction,
  // near head-on and converging; a candidate breaks it if the relative
  // motion against one of them circles clockwise (its Eq. 10 share and the
  // vertical rule of EffectiveVelocity applied).
  std::vector<ConeObstacle> ruled;
  for (const ConeObstacle& o : obs) {
    if (c.passing_rule != PassingRule::kCounterClockwise) break;
    if (ConflictMarginWithLag(o, own, pref_v, lag_for(pref_yaw, pref_el), c.cone_horizon_s) > 0.0) continue;
    const double vv = o.velocity_mps.norm() * own.norm();
    if (!(vv > 0.0 && o.velocity_mps.dot(own) <= std::cos(c.passing_rule_angle_rad) * vv)) continue;
    if (o.position_m.dot(o.velocity_mps - own) < 0.0) ruled.push_back(o);
  }
  const auto breaks = [&](const Eigen::Vector3d& v) {
    for (const ConeObstacle& o : ruled) {
      const double share = o.share > 1e-6 ? o.share : 1e-6;
      Eigen::Vector3d v_eff = own + (v - own) / share;
      if ((v - own).z() * o.position_m.z() >= 0.0) v_eff.z() = v.z();
      const Eigen::Vector3d u = o.velocity_mps - v_eff;
      if (o.position_m.x() * u.y() - o.position_m.y() * u.x() < 0.0) return true;
    }
    return false;
  };
  std::vector<ConeObstacle> ungrown = obs;
  for (ConeObstacle& o : ungrown) {
    o.velocity_radius_mps = 0.0;
    o.velocity_half_mps.setZero();
  }
  struct Cand {
    double yaw, el, cost, m;
    bool breaks;
    Eigen::Vector3d v;
    double lag;
  };
  std::vector<Cand> all;
  for (const CandidateOffset& k : grid) {
    const double el = pref_el + k.elevation_rad;
    if (std::fabs(el) > c.max_elevation_rad + 1e-9 && k.elevation_rad != 0.0) continue;
    const double yaw = WrapAngle(pref_yaw + k.heading_rad);
    double cost = std::fabs(k.heading_rad) + wv * std::fabs(k.elevation_rad) +
                  wt * (std::fabs(WrapAngle(yaw - own_yaw)) + wv * std::fabs(el - own_el));
    const Eigen::Vector3d v = speed * FlightDirection(el, yaw);
    const bool b = breaks(v);
    if (b) cost += c.passing_rule_cost_rad;
    all.push_back({yaw, el, cost, margin(v, lag_for(yaw, el)), b, v, lag_for(yaw, el)});
  }
  double best_cost = kInf;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const bool preferred = grid[i].heading_rad == 0.0 && grid[i].elevation_rad == 0.0;
    if (!preferred && all[i].m > 0.0 && all[i].cost < best_cost) {
      best_cost = all[i].cost;
      r.yaw_rad = all[i].yaw;
      r.path_angle_rad = all[i].el;
      r.worst_margin_m = all[i].m;
    }
  }
  if (best_cost < kInf) return r;
  r.blocked = true;
  double best = -kInf;
  for (Cand& k : all) {
    if (c.blocked_choice == BlockedChoice::kMidpointClearance) k.m = margin_against(ungrown, k.v, k.lag);
    const double score = k.m - (k.breaks ? c.passing_rule_margin_m : 0.0);
    if (score > best + 1e-9 || (score >= best - 1e-9 && k.cost < best_cost)) {
      best = std::max(best, score);
      best_cost = k.cost;
      r.yaw_rad = k.yaw;
      r.path_angle_rad = k.el;
      r.worst_margin_m = k.m;
    }
  }
  return r;
}

TEST(ChooseFreeHeading, OptimisedScansGiveThePlainScansCommandBitForBit) {
  // Random swarms around the agent (1 to 40 obstacles, some inside their
  // safe spheres), both turn models, both responsibilities, a climbing way-point:
  // free, avoiding and fully blocked cases all occur.
  Rng rng(12345);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.Uniform(); };
  int free = 0, avoiding = 0, blocked = 0;
  for (int trial = 0; trial < 750; ++trial) {
    AvoidanceConfig c;
    if (trial % 3 == 1) c.turn_model = TurnModel::kInstant;
    if (trial % 5 == 2) c.responsibility = Responsibility::kFull;
    // From trial 300 on, the options the presets leave off: the passing
    // convention (at any angle or near head-on only, with and without a
    // cost when free, lexicographic or a margin penalty when blocked) and
    // the blocked choice without the velocity box's growth.
    if (trial >= 300) {
      c.passing_rule = trial % 4 == 3 ? PassingRule::kNone : PassingRule::kCounterClockwise;
      c.passing_rule_angle_rad = trial % 2 ? 0.0 : 0.75 * kPi;
      c.passing_rule_cost_rad = trial % 7 < 3 ? 0.0 : 0.5 * (trial % 7);
      if (trial % 11 < 4) c.passing_rule_margin_m = 2.0 * (trial % 11);
      if (trial % 6 < 3) c.blocked_choice = BlockedChoice::kMidpointClearance;
    }
    // From trial 450 on, some with a limit on the velocity box's growth.
    const double growth_limit = trial >= 450 && trial % 3 != 0 ? 0.5 * (trial % 13) : kInf;
    // From trial 600 on, the cones from the boxes (ConeUncertainty::kBox).
    const bool box = trial >= 600;
    const auto g = MakeCandidateGrid(c);
    const int n = 1 + trial % 40;
    const double spread = trial % 2 ? 60.0 : 200.0;
    std::vector<ConeObstacle> obs;
    for (int i = 0; i < n; ++i) {
      ConeObstacle o = Obstacle({uniform(-spread, spread), uniform(-spread, spread), uniform(-20, 20)},
                                18.0 * FlightDirection(uniform(-0.3, 0.3), uniform(-kPi, kPi)));
      o.position_radius_m = uniform(0.5, 2.5);
      o.velocity_radius_mps = uniform(0.0, 8.0);
      o.growth_limit_s = growth_limit;
      if (box) {
        o.box = true;
        o.position_half_m = Eigen::Vector3d(uniform(0.2, 1.5), uniform(0.2, 1.5), uniform(0.2, 1.5));
        o.velocity_half_mps = Eigen::Vector3d(uniform(0.0, 4.5), uniform(0.0, 4.5), uniform(0.0, 4.5));
        o.position_radius_m = o.position_half_m.norm();
        o.velocity_radius_mps = o.velocity_half_mps.norm();
      }
      if (c.responsibility == Responsibility::kReciprocal) o.share = uniform(0.3, 0.7);
      obs.push_back(o);
    }
    const Eigen::Vector3d own = 18.0 * FlightDirection(uniform(-0.3, 0.3), uniform(-kPi, kPi));
    const double pref_yaw = uniform(-kPi, kPi), pref_el = uniform(-0.2, 0.2);
    const TurnLimits limits;
    const auto got = ChooseFreeHeading(obs, g, own, 18, pref_yaw, pref_el, c, limits);
    const auto want = ReferenceChoice(obs, g, own, 18, pref_yaw, pref_el, c, limits);
    ASSERT_EQ(got.preferred_free, want.preferred_free) << "trial " << trial;
    ASSERT_EQ(got.blocked, want.blocked) << "trial " << trial;
    EXPECT_EQ(got.yaw_rad, want.yaw_rad) << "trial " << trial;
    EXPECT_EQ(got.path_angle_rad, want.path_angle_rad) << "trial " << trial;
    EXPECT_EQ(got.worst_margin_m, want.worst_margin_m) << "trial " << trial;
    (got.preferred_free ? free : got.blocked ? blocked : avoiding)++;
  }
  // The trials cover every branch.
  EXPECT_GT(free, 10);
  EXPECT_GT(avoiding, 10);
  EXPECT_GT(blocked, 10);
}

}  // namespace
}  // namespace uavsim::core
