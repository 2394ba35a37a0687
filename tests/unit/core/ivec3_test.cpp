// IVec3: hand-computed cases and seeded "f(v) in F(V)" property tests.
//
// The reference value of each compound operation (Dot, Cross, a rotation...)
// is computed in 400-bit binary floating point, which is exact for the sums
// of products of the moderate doubles drawn here, so containment is checked
// against the true real result rather than a double approximation of it.
#include "core/ivec3.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <boost/multiprecision/cpp_bin_float.hpp>

namespace uavsim::core {
namespace {

namespace mp = boost::multiprecision;
using Big = mp::number<mp::cpp_bin_float<400, mp::digit_base_2>, mp::et_off>;
using BigVec = std::array<Big, 3>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBoxes = 2500;  // random boxes (pairs) per property
constexpr int kPoints = 5;    // random points per box

using Gen = std::mt19937_64;
double U(Gen& g, double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
int Pick(Gen& g, int n) { return std::uniform_int_distribution<int>(0, n - 1)(g); }

// A component interval: degenerate, a few ulps, tiny, medium or wide; around
// ordinary values, around zero, or touching zero.
Interval RandomComponent(Gen& g) {
  double c = 0.0;
  switch (Pick(g, 4)) {
    case 0: c = U(g, -100, 100); break;
    case 1: c = U(g, -1, 1); break;
    case 2: c = 0.0; break;
    default: {
      const double w = U(g, 0.001, 20);
      return Pick(g, 2) ? Interval(0.0, w) : Interval(-w, 0.0);
    }
  }
  double w = 0.0;
  switch (Pick(g, 5)) {
    case 0: return Interval(c);
    case 1: return Interval(c, std::nextafter(std::nextafter(c, kInf), kInf));
    case 2: w = std::pow(10.0, U(g, -9, -4)); break;
    case 3: w = U(g, 0.01, 5); break;
    default: w = U(g, 5, 50); break;
  }
  const double f = U(g, 0, 1);
  return Interval(c - f * w, c + (1 - f) * w);
}

IVec3 RandomBox(Gen& g) { return {RandomComponent(g), RandomComponent(g), RandomComponent(g)}; }

double RandomPoint(Gen& g, const Interval& x) {
  switch (Pick(g, 4)) {
    case 0: return x.lo();
    case 1: return x.hi();
    default: return std::clamp(x.lo() + U(g, 0, 1) * (x.hi() - x.lo()), x.lo(), x.hi());
  }
}

Eigen::Vector3d RandomPoint(Gen& g, const IVec3& v) {
  return {RandomPoint(g, v.x), RandomPoint(g, v.y), RandomPoint(g, v.z)};
}

BigVec ToBig(const Eigen::Vector3d& p) { return {Big(p.x()), Big(p.y()), Big(p.z())}; }
Big BigDot(const BigVec& a, const BigVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

::testing::AssertionResult Encloses(const Interval& r, const Big& v) {
  if (!std::isnan(r.lo()) && !std::isnan(r.hi()) && !r.IsEmpty() && Big(r.lo()) <= v && v <= Big(r.hi())) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << r.ToString() << " misses " << v.convert_to<double>();
}

::testing::AssertionResult Encloses(const IVec3& r, const BigVec& v) {
  const Interval* c[3] = {&r.x, &r.y, &r.z};
  for (int i = 0; i < 3; ++i) {
    auto res = Encloses(*c[i], v[i]);
    if (!res) return res << " (component " << i << ")";
  }
  return ::testing::AssertionSuccess();
}

// r encloses [lo, hi] and exceeds it by at most 1e-14 relative on each side
// (a few ulps of accumulated outward rounding).
::testing::AssertionResult Near(const Interval& r, double lo, double hi) {
  const double tol = 1e-14 * (1 + std::max(std::fabs(lo), std::fabs(hi)));
  if (!r.IsEmpty() && r.lo() <= lo && r.hi() >= hi && r.lo() >= lo - tol && r.hi() <= hi + tol) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << r.ToString() << " vs [" << lo << ", " << hi << "]";
}

std::string Str(const IVec3& v) { return v.x.ToString() + v.y.ToString() + v.z.ToString(); }

TEST(IVec3Property, LinearOperations) {
  Gen g(101);
  int n = 0;
  for (int i = 0; i < kBoxes; ++i) {
    const IVec3 A = RandomBox(g), B = RandomBox(g);
    const Interval S = RandomComponent(g);
    const IVec3 sum = A + B, diff = A - B, neg = -A, right = A * S, left = S * A, quot = A / S;
    for (int k = 0; k < kPoints; ++k) {
      const BigVec a = ToBig(RandomPoint(g, A)), b = ToBig(RandomPoint(g, B));
      const double s = RandomPoint(g, S);
      EXPECT_TRUE(Encloses(sum, {a[0] + b[0], a[1] + b[1], a[2] + b[2]})) << Str(A) << Str(B);
      EXPECT_TRUE(Encloses(diff, {a[0] - b[0], a[1] - b[1], a[2] - b[2]})) << Str(A) << Str(B);
      EXPECT_TRUE(Encloses(neg, {-a[0], -a[1], -a[2]})) << Str(A);
      const BigVec as = {a[0] * s, a[1] * s, a[2] * s};
      EXPECT_TRUE(Encloses(right, as)) << Str(A) << S.ToString();
      EXPECT_TRUE(Encloses(left, as)) << Str(A) << S.ToString();
      if (s != 0.0) {
        EXPECT_TRUE(Encloses(quot, {a[0] / s, a[1] / s, a[2] / s})) << Str(A) << S.ToString() << s;
      }
      ++n;
    }
  }
  EXPECT_GE(n, 10000);
}

TEST(IVec3Property, Products) {
  Gen g(102);
  int n = 0;
  for (int i = 0; i < kBoxes; ++i) {
    const IVec3 A = RandomBox(g), B = RandomBox(g);
    const Interval dot = Dot(A, B), sq = SquaredNorm(A);
    const IVec3 cross = Cross(A, B);
    EXPECT_GE(sq.lo(), 0.0);
    EXPECT_TRUE(Dot(A, A).Contains(sq)) << Str(A);  // SquaredNorm is the tighter one
    for (int k = 0; k < kPoints; ++k) {
      const BigVec a = ToBig(RandomPoint(g, A)), b = ToBig(RandomPoint(g, B));
      EXPECT_TRUE(Encloses(dot, BigDot(a, b))) << Str(A) << Str(B);
      EXPECT_TRUE(Encloses(sq, BigDot(a, a))) << Str(A);
      const BigVec c = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
      EXPECT_TRUE(Encloses(cross, c)) << Str(A) << Str(B);
      ++n;
    }
  }
  EXPECT_GE(n, 10000);
}

TEST(IVec3Property, NormAndUnit) {
  Gen g(103);
  int n = 0, bounded_units = 0;
  for (int i = 0; i < kBoxes; ++i) {
    const IVec3 A = RandomBox(g);
    const Interval norm = Norm(A);
    const IVec3 unit = Unit(A);
    EXPECT_GE(norm.lo(), 0.0);
    // Tightness: the box magnitude is the exact range of |v|, which is also
    // what sqrt(SquaredNorm) encloses; they agree up to rounding.
    const Interval ref = Sqrt(SquaredNorm(A));
    EXPECT_NEAR(norm.lo(), ref.lo(), 1e-14 * (1 + ref.hi())) << Str(A);
    EXPECT_NEAR(norm.hi(), ref.hi(), 1e-14 * (1 + ref.hi())) << Str(A);
    if (unit.IsBounded()) ++bounded_units;
    for (int k = 0; k < kPoints; ++k) {
      const BigVec a = ToBig(RandomPoint(g, A));
      const Big len = mp::sqrt(BigDot(a, a));
      EXPECT_TRUE(Encloses(norm, len)) << Str(A);
      if (len == 0) continue;  // the unit vector of 0 is undefined
      EXPECT_TRUE(Encloses(unit, {a[0] / len, a[1] / len, a[2] / len})) << Str(A);
      ++n;
    }
  }
  EXPECT_GE(n, 10000);
  EXPECT_GT(bounded_units, kBoxes / 4);
}

// Norm forms only the two bounds it returns; the result is the same, bit
// for bit, as the hull of the square roots of both interval sums (its
// formulation before), on random, huge, tiny, unbounded and zero boxes.
TEST(IVec3Property, NormIsTheHullOfBothSumsBitForBit) {
  const auto hull_of_sums = [](const IVec3& a) {
    const Interval lo2 = Sqr(Interval(a.x.Mig())) + Sqr(Interval(a.y.Mig())) + Sqr(Interval(a.z.Mig()));
    const Interval hi2 = Sqr(Interval(a.x.Mag())) + Sqr(Interval(a.y.Mag())) + Sqr(Interval(a.z.Mag()));
    return Hull(Sqrt(lo2), Sqrt(hi2));
  };
  Gen g(107);
  std::vector<IVec3> boxes;
  for (int i = 0; i < 20 * kBoxes; ++i) {
    IVec3 b = RandomBox(g);
    const double scale = std::pow(10.0, U(g, -160, 160));
    if (Pick(g, 3) == 0) b = b * Interval(scale);
    boxes.push_back(b);
  }
  boxes.push_back({Interval(0.0), Interval(0.0), Interval(0.0)});
  boxes.push_back({Interval(1.0, kInf), Interval(-2.0, 3.0), Interval(5.0)});
  boxes.push_back({Interval(-kInf, kInf), Interval(0.0), Interval(0.0)});
  boxes.push_back({Interval(1e300, 1.5e300), Interval(1e300), Interval(-1e300)});
  boxes.push_back({Interval(1e-300, 2e-300), Interval(5e-324), Interval(0.0)});
  int differ = 0;
  for (const IVec3& b : boxes) {
    const Interval got = Norm(b), want = hull_of_sums(b);
    const bool same =
        got.lo() == want.lo() && got.hi() == want.hi() && std::signbit(got.lo()) == std::signbit(want.lo());
    if (!same) {
      ++differ;
      ADD_FAILURE() << Str(b) << ": " << got.ToString() << " against " << want.ToString();
      if (differ > 5) break;
    }
  }
  EXPECT_EQ(differ, 0);
}

TEST(IVec3Property, MultiplyByRotation) {
  Gen g(104);
  int n = 0;
  for (int i = 0; i < kBoxes; ++i) {
    const Eigen::Vector3d axis = Eigen::Vector3d(U(g, -1, 1), U(g, -1, 1), U(g, -1, 1)).normalized();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(U(g, -4, 4), axis).toRotationMatrix();
    const IVec3 A = RandomBox(g);
    const IVec3 rotated = Multiply(R, A);
    for (int k = 0; k < kPoints; ++k) {
      const BigVec a = ToBig(RandomPoint(g, A));
      BigVec r;
      for (int row = 0; row < 3; ++row) r[row] = BigDot(ToBig(R.row(row).transpose()), a);
      EXPECT_TRUE(Encloses(rotated, r)) << Str(A);
      ++n;
    }
  }
  EXPECT_GE(n, 10000);
}

TEST(IVec3Property, HullIntersectAround) {
  Gen g(105);
  for (int i = 0; i < kBoxes; ++i) {
    const IVec3 A = RandomBox(g), B = RandomBox(g);
    const IVec3 H = Hull(A, B), I = Intersect(A, B);
    for (int k = 0; k < kPoints; ++k) {
      const Eigen::Vector3d p = RandomPoint(g, Pick(g, 2) ? A : B);
      EXPECT_TRUE(H.Contains(p));
      EXPECT_EQ(I.Contains(p), A.Contains(p) && B.Contains(p));
    }
    const Eigen::Vector3d c = RandomPoint(g, A);
    const double r = U(g, 0, 3);
    const IVec3 box = IVec3::Around(c, r);
    EXPECT_TRUE(box.Contains(c + Eigen::Vector3d(r, -r, r)));
    EXPECT_TRUE(box.Contains(c - Eigen::Vector3d(r, r, -r)));
    EXPECT_LE(box.MaxWidth(), 2 * r + 1e-12 * (1 + c.cwiseAbs().maxCoeff()));
  }
}

TEST(IVec3Hand, Arithmetic) {
  const IVec3 a{Interval(1, 2), Interval(-1, 1), Interval(3)};
  const IVec3 b{Interval(0.5), Interval(2, 4), Interval(-2, -1)};
  const IVec3 s = a + b;
  EXPECT_TRUE(Near(s.x, 1.5, 2.5));
  EXPECT_TRUE(Near(s.y, 1, 5));
  EXPECT_TRUE(Near(s.z, 1, 2));
  EXPECT_TRUE(Near((a - b).y, -5, -1));
  EXPECT_TRUE(Near((a * Interval(-2, 1)).x, -4, 2));
  EXPECT_TRUE(Near((Interval(2) * a).z, 6, 6));
  EXPECT_TRUE(Near((a / Interval(2)).x, 0.5, 1));
  EXPECT_FALSE((a / Interval(-1, 1)).IsBounded());
  EXPECT_TRUE(Near(Dot(a, b), 0.5 - 4 - 6, 1 + 4 - 3));  // [-9.5, 2]
  const IVec3 line{Interval(-1, 2), Interval(0.0), Interval(0.0)};
  EXPECT_TRUE(Near(SquaredNorm(line), 0, 4));
  EXPECT_EQ(SquaredNorm(line).lo(), 0.0);  // never below zero
  EXPECT_TRUE(Near(Dot(line, line), -2, 4));
  EXPECT_TRUE(Near(Interval(1) / SquaredNorm(line), 0.25, kInf));
  EXPECT_EQ((Interval(1) / SquaredNorm(line)).hi(), kInf);
  const IVec3 ex{Interval(1), Interval(0.0), Interval(0.0)};
  const IVec3 ey{Interval(0.0), Interval(1), Interval(0.0)};
  const IVec3 ez = Cross(ex, ey);
  EXPECT_EQ(ez.x, Interval(0.0));
  EXPECT_EQ(ez.y, Interval(0.0));
  EXPECT_TRUE(Near(ez.z, 1, 1));
  EXPECT_EQ(-a.x, Interval(-2, -1));
}

TEST(IVec3Hand, NormUnitMultiply) {
  EXPECT_TRUE(Near(Norm(IVec3{Interval(3), Interval(4), Interval(0.0)}), 5, 5));
  EXPECT_TRUE(Near(Norm(IVec3{Interval(-4, -3), Interval(0.0), Interval(0.0)}), 3, 4));
  const Interval n = Norm(IVec3{Interval(1, 2), Interval(-1, 1), Interval(0.0)});
  EXPECT_TRUE(Near(n, 1, std::sqrt(5.0)));  // mig = (1, 0, 0), mag = (2, 1, 0)
  EXPECT_EQ(Norm(IVec3{Interval(0, 1), Interval(-1, 1), Interval(0.0)}).lo(), 0.0);
  const IVec3 u = Unit(IVec3{Interval(3), Interval(4), Interval(0.0)});
  EXPECT_TRUE(Near(u.x, 0.6, 0.6));
  EXPECT_TRUE(Near(u.y, 0.8, 0.8));
  EXPECT_EQ(u.z, Interval(0.0));
  // A box touching the origin has unbounded unit-vector components.
  EXPECT_FALSE(Unit(IVec3{Interval(0, 1), Interval(0.0), Interval(0.0)}).IsBounded());
  Eigen::Matrix3d rz;  // exact quarter turn about z
  rz << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const IVec3 r = Multiply(rz, IVec3{Interval(1, 2), Interval(3, 4), Interval(5, 6)});
  EXPECT_TRUE(Near(r.x, -4, -3));
  EXPECT_TRUE(Near(r.y, 1, 2));
  EXPECT_TRUE(Near(r.z, 5, 6));
  const IVec3 p(Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.Mid(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.MaxWidth(), 0.0);
}

TEST(IVec3Hand, EmptyAndUnbounded) {
  const IVec3 e{Interval::Empty(), Interval(1), Interval(2)};
  const IVec3 a{Interval(1, 2), Interval(1, 2), Interval(1, 2)};
  EXPECT_TRUE(e.IsEmpty());
  EXPECT_TRUE((e + a).IsEmpty());
  EXPECT_TRUE((a - e).IsEmpty());
  EXPECT_TRUE((e * Interval(2)).IsEmpty());
  EXPECT_TRUE(Dot(e, a).IsEmpty());
  EXPECT_TRUE(SquaredNorm(e).IsEmpty());
  EXPECT_TRUE(Cross(a, e).IsEmpty());
  EXPECT_TRUE(Norm(e).IsEmpty());
  EXPECT_TRUE(Unit(e).IsEmpty());
  EXPECT_TRUE(Multiply(Eigen::Matrix3d::Identity(), e).IsEmpty());
  EXPECT_THROW(e.Mid(), std::logic_error);
  EXPECT_THROW(IVec3::Around(Eigen::Vector3d::Zero(), -1.0), std::invalid_argument);
  const IVec3 wide{Interval::Entire(), Interval(0.0), Interval(0, kInf)};
  EXPECT_EQ(Norm(wide), Interval(0, kInf));
  EXPECT_EQ(SquaredNorm(wide), Interval(0, kInf));
  const Interval d = Dot(wide, a);
  EXPECT_FALSE(std::isnan(d.lo()) || std::isnan(d.hi()));
  EXPECT_EQ(d, Interval::Entire());
  const IVec3 m = Multiply(Eigen::Matrix3d::Identity(), wide);
  // The zero matrix entries contribute exactly 0 (not NaN, not Entire).
  EXPECT_EQ(m.x, Interval::Entire());
  EXPECT_EQ(m.y, Interval(0.0));
  EXPECT_EQ(m.z, Interval(0, kInf));
}

}  // namespace
}  // namespace uavsim::core
