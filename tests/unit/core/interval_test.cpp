// Interval: hand-computed cases and seeded "f(x) in F(X)" property tests.
//
// Containment references: for + - * / sqr sqrt the double result of the
// point operation is the exact result rounded to nearest, and rounding is
// monotone, so it lies inside any enclosure with double bounds. For sin, cos
// and atan2 the reference is the long double libm value.
#include "core/interval.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace uavsim::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;
constexpr long double kPiL = 3.141592653589793238462643383279502884L;
constexpr int kBoxes = 4000;  // random interval (pairs) per property
constexpr int kPoints = 6;    // random points per interval (pair)

using Gen = std::mt19937_64;
double U(Gen& g, double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
int Pick(Gen& g, int n) { return std::uniform_int_distribution<int>(0, n - 1)(g); }

// Intervals of varied position (ordinary, large, near the extrema and zeros
// of sin/cos, around and touching zero) and width (degenerate, a few ulps,
// tiny, medium, about 2*pi, wide).
Interval RandomInterval(Gen& g) {
  double c = 0.0;
  switch (Pick(g, 6)) {
    case 0: c = U(g, -10, 10); break;
    case 1: c = U(g, -1e4, 1e4); break;
    case 2: c = (Pick(g, 41) - 20) * (0.5 * kPi) + U(g, -1e-6, 1e-6) * (Pick(g, 2) ? 1 : 1e-9); break;
    case 3: c = U(g, -1, 1) * 1e-3; break;
    case 4: {  // touches zero: [0, w], [-w, 0] or [-0.0, w]
      const double w = std::pow(10.0, U(g, -8, 1.5));
      switch (Pick(g, 3)) {
        case 0: return Interval(0.0, w);
        case 1: return Interval(-w, 0.0);
        default: return Interval(-0.0, w);
      }
    }
    default: c = 0.0; break;
  }
  double w = 0.0;
  switch (Pick(g, 6)) {
    case 0: return Interval(c);
    case 1: {  // near-degenerate: a few ulps
      double hi = c;
      for (int k = Pick(g, 6) + 1; k > 0; --k) hi = std::nextafter(hi, kInf);
      return Interval(c, hi);
    }
    case 2: w = std::pow(10.0, U(g, -12, -5)); break;
    case 3: w = U(g, 0.01, 3.0); break;
    case 4: w = U(g, 3.0, 7.0); break;
    default: w = U(g, 7.0, 60.0); break;
  }
  const double f = U(g, 0, 1);
  return Interval(c - f * w, c + (1 - f) * w);
}

double RandomPoint(Gen& g, const Interval& x) {
  switch (Pick(g, 5)) {
    case 0: return x.lo();
    case 1: return x.hi();
    default: return std::clamp(x.lo() + U(g, 0, 1) * (x.hi() - x.lo()), x.lo(), x.hi());
  }
}

bool HasNaN(const Interval& r) { return std::isnan(r.lo()) || std::isnan(r.hi()); }

::testing::AssertionResult Encloses(const Interval& r, long double v) {
  if (!HasNaN(r) && !r.IsEmpty() && r.lo() <= v && v <= r.hi()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << r.ToString() << " misses " << static_cast<double>(v);
}

// r encloses [lo, hi] (the tightest double enclosure of a hand-computed
// result) and is at most two ulps wider on each finite side; infinite bounds
// must match. Holds for directed rounding and for ulp-outward rounding alike.
::testing::AssertionResult Tight(const Interval& r, double lo, double hi) {
  auto ok = [](double got, double want, double dir) {
    if (std::isinf(want)) return got == want;
    const double limit = std::nextafter(std::nextafter(want, dir), dir);
    return dir < 0 ? (got <= want && got >= limit) : (got >= want && got <= limit);
  };
  if (!r.IsEmpty() && ok(r.lo(), lo, -kInf) && ok(r.hi(), hi, kInf)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << r.ToString() << " is not a tight enclosure of [" << lo << ", " << hi << "]";
}

using Binary = std::function<Interval(const Interval&, const Interval&)>;
using PointBinary = std::function<long double(double, double)>;

// Checks f(x, y) in F(X, Y) for random X, Y, x, y; skip(x, y) leaves out
// points outside the domain. Returns the number of points checked.
int CheckBinary(std::uint64_t seed, const Binary& F, const PointBinary& f,
                const std::function<bool(double, double)>& skip = nullptr) {
  Gen g(seed);
  int n = 0;
  for (int i = 0; i < kBoxes; ++i) {
    const Interval X = RandomInterval(g), Y = RandomInterval(g);
    const Interval R = F(X, Y);
    for (int k = 0; k < kPoints; ++k) {
      const double x = RandomPoint(g, X), y = RandomPoint(g, Y);
      if (skip && skip(x, y)) continue;
      EXPECT_TRUE(Encloses(R, f(x, y))) << "X=" << X.ToString() << " Y=" << Y.ToString() << " x=" << x << " y=" << y;
      ++n;
    }
  }
  return n;
}

int CheckUnary(std::uint64_t seed, const std::function<Interval(const Interval&)>& F,
               const std::function<long double(double)>& f) {
  return CheckBinary(
      seed, [&](const Interval& X, const Interval&) { return F(X); }, [&](double x, double) { return f(x); });
}

TEST(IntervalProperty, Arithmetic) {
  EXPECT_GE(CheckBinary(1, std::plus<Interval>(), [](double x, double y) { return x + y; }), 10000);
  EXPECT_GE(CheckBinary(2, std::minus<Interval>(), [](double x, double y) { return x - y; }), 10000);
  EXPECT_GE(CheckBinary(3, std::multiplies<Interval>(), [](double x, double y) { return x * y; }), 10000);
  EXPECT_GE(CheckBinary(
                4, std::divides<Interval>(), [](double x, double y) { return x / y; },
                [](double, double y) { return y == 0.0; }),
            10000);
}

TEST(IntervalProperty, DivideSplit) {
  Gen g(5);
  int n = 0, split = 0;
  for (int i = 0; i < kBoxes; ++i) {
    const Interval X = RandomInterval(g), Y = RandomInterval(g);
    const SplitQuotient q = DivideSplit(X, Y);
    const Interval hull = X / Y;
    if (q.second) {
      ++split;
      ASSERT_FALSE(q.first.IsEmpty());
      ASSERT_FALSE(q.second->IsEmpty());
      EXPECT_LT(q.first.hi(), q.second->lo()) << X.ToString() << " / " << Y.ToString();
      EXPECT_TRUE(hull.Contains(Hull(q.first, *q.second)));
    } else {
      EXPECT_TRUE(hull.Contains(q.first));
    }
    for (int k = 0; k < kPoints; ++k) {
      const double x = RandomPoint(g, X), y = RandomPoint(g, Y);
      if (y == 0.0) continue;
      const double v = x / y;
      EXPECT_TRUE(q.first.Contains(v) || (q.second && q.second->Contains(v)))
          << X.ToString() << " / " << Y.ToString() << " x=" << x << " y=" << y;
      ++n;
    }
  }
  EXPECT_GE(n, 10000);
  EXPECT_GT(split, 100);  // the generator does produce two-piece quotients
}

TEST(IntervalProperty, UnaryFunctions) {
  EXPECT_GE(CheckUnary(6, Sqr, [](double x) { return x * x; }), 10000);
  EXPECT_GE(CheckUnary(7, Abs, [](double x) { return std::fabs(x); }), 10000);
  EXPECT_GE(CheckUnary(8, Sin, [](double x) { return std::sin(static_cast<long double>(x)); }), 10000);
  EXPECT_GE(CheckUnary(9, Cos, [](double x) { return std::cos(static_cast<long double>(x)); }), 10000);
  EXPECT_GE(CheckBinary(
                10, [](const Interval& X, const Interval&) { return Sqrt(X); },
                [](double x, double) { return std::sqrt(x); }, [](double x, double) { return x < 0.0; }),
            10000);
}

TEST(IntervalProperty, Atan2) {
  // Angles of real points: -0.0 is 0, whose angle behind the origin is +pi.
  const int n = CheckBinary(
      11, [](const Interval& Y, const Interval& X) { return Atan2(Y, X); },
      [](double y, double x) { return std::atan2(static_cast<long double>(y == 0.0 ? 0.0 : y), x); },
      [](double y, double x) { return y == 0.0 && x == 0.0; });
  EXPECT_GE(n, 10000);
}

TEST(IntervalProperty, HullAndIntersect) {
  Gen g(12);
  int n = 0;
  for (int i = 0; i < kBoxes; ++i) {
    const Interval A = RandomInterval(g);
    // Half the time B overlaps A: it is centred on a point of A.
    Interval B = RandomInterval(g);
    if (Pick(g, 2)) B = Interval(RandomPoint(g, A)) + Interval(-B.Radius(), B.Radius());
    const Interval H = Hull(A, B), I = Intersect(A, B);
    EXPECT_EQ(H.lo(), std::min(A.lo(), B.lo()));
    EXPECT_EQ(H.hi(), std::max(A.hi(), B.hi()));
    for (int k = 0; k < kPoints; ++k) {
      const double x = RandomPoint(g, Pick(g, 2) ? A : B);
      EXPECT_TRUE(H.Contains(x));
      EXPECT_EQ(I.Contains(x), A.Contains(x) && B.Contains(x)) << A.ToString() << B.ToString() << x;
      ++n;
    }
  }
  EXPECT_GE(n, 10000);
}

// Tightness: for bounded operands each bound of + - * / is within one ulp
// of the nearest-rounded extreme corner; sin and cos are within 1e-9 of the
// true range. Catches "always Entire" style bugs that containment misses.
TEST(IntervalProperty, Tightness) {
  Gen g(13);
  for (int i = 0; i < kBoxes; ++i) {
    const Interval X = RandomInterval(g), Y = RandomInterval(g);
    const std::function<double(double, double)> ops[4] = {std::plus<double>(), std::minus<double>(),
                                                          std::multiplies<double>(), std::divides<double>()};
    const Interval R[4] = {X + Y, X - Y, X * Y, Y.Contains(0.0) ? Interval(0.0) : X / Y};
    for (int op = 0; op < (Y.Contains(0.0) ? 3 : 4); ++op) {
      const double c[4] = {ops[op](X.lo(), Y.lo()), ops[op](X.lo(), Y.hi()), ops[op](X.hi(), Y.lo()),
                           ops[op](X.hi(), Y.hi())};
      EXPECT_GE(R[op].lo(), std::nextafter(*std::min_element(c, c + 4), -kInf)) << op << X.ToString() << Y.ToString();
      EXPECT_LE(R[op].hi(), std::nextafter(*std::max_element(c, c + 4), kInf)) << op << X.ToString() << Y.ToString();
    }
    if (X.Width() >= 6.3) continue;
    for (int fn = 0; fn < 2; ++fn) {  // true range of sin (phase pi/2) or cos (phase 0)
      const long double phase = fn == 0 ? kPiL / 2 : 0.0L;
      auto f = [fn](long double v) { return fn == 0 ? std::sin(v) : std::cos(v); };
      auto hits = [&](long double p) {
        return std::floor((X.hi() - p) / (2 * kPiL)) >= std::ceil((X.lo() - p) / (2 * kPiL));
      };
      const long double top = hits(phase) ? 1.0L : std::max(f(X.lo()), f(X.hi()));
      const long double bottom = hits(phase + kPiL) ? -1.0L : std::min(f(X.lo()), f(X.hi()));
      const Interval S = fn == 0 ? Sin(X) : Cos(X);
      EXPECT_LE(S.hi(), top + 1e-9L) << fn << X.ToString();
      EXPECT_GE(S.lo(), bottom - 1e-9L) << fn << X.ToString();
    }
  }
}

// Unbounded and special operands: no operation may ever produce a NaN bound,
// and finite points of the operands still map into the result.
TEST(IntervalProperty, UnboundedNeverNaN) {
  Gen g(14);
  const Interval specials[] = {Interval::Entire(),  Interval(0.0, kInf),   Interval(-kInf, 0.0),
                               Interval(0.0),       Interval(kInf),        Interval(-kInf),
                               Interval(1.0, kInf), Interval(-kInf, -2.0), Interval(-0.0, 0.0)};
  auto operand = [&]() {
    return Pick(g, 2) ? specials[Pick(g, static_cast<int>(std::size(specials)))] : RandomInterval(g);
  };
  int n = 0;
  for (int i = 0; i < 20000; ++i) {
    const Interval X = operand(), Y = operand();
    const SplitQuotient q = DivideSplit(X, Y);
    const Interval results[] = {X + Y,  X - Y,      X * Y,          X / Y,  q.first, q.second.value_or(X),
                                Sqr(X), Sqrt(X),    Abs(X),         Sin(X), Cos(X),  Atan2(X, Y),
                                -X,     Hull(X, Y), Intersect(X, Y)};
    for (const Interval& r : results) {
      ASSERT_FALSE(HasNaN(r)) << X.ToString() << " " << Y.ToString();
      ++n;
    }
    if (!std::isfinite(X.lo()) && !std::isfinite(X.hi()) && X.lo() == X.hi()) continue;
    const double x = std::clamp(U(g, -1e6, 1e6), X.lo(), X.hi());
    const double y = std::clamp(U(g, -1e6, 1e6), Y.lo(), Y.hi());
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    EXPECT_TRUE(Encloses(X * Y, x * y)) << X.ToString() << Y.ToString();
    EXPECT_TRUE(Encloses(X + Y, x + y)) << X.ToString() << Y.ToString();
    if (y != 0.0) {
      EXPECT_TRUE(Encloses(X / Y, x / y)) << X.ToString() << Y.ToString();
    }
  }
  EXPECT_GE(n, 10000);
}

// The bounds of + - * / sqrt on points, against the hardware's directed
// rounding (volatile operands keep the operations inside the mode switch).
double Directed(int mode, double x, double y, char op) {
  volatile double vx = x, vy = y, out = 0.0;
  std::fesetround(mode);
  switch (op) {
    case '+': out = vx + vy; break;
    case '-': out = vx - vy; break;
    case '*': out = vx * vy; break;
    case '/': out = vx / vy; break;
    default: out = std::sqrt(vx); break;
  }
  std::fesetround(FE_TONEAREST);
  return out;
}

// Over the whole double range (subnormal to overflow, exact and cancelling
// cases) every bound is sound and at most one ulp looser than directed
// rounding; in the ordinary range (|v| in 2^[-400, 400]) it is identical.
TEST(IntervalProperty, BoundsMatchDirectedRounding) {
  Gen g(15);
  int n = 0, identical = 0, ordinary = 0;
  for (int i = 0; i < 20000; ++i) {
    const bool full = Pick(g, 2) == 0;
    auto draw = [&]() {
      const double m = Pick(g, 4) == 0 ? Pick(g, 64) : U(g, 1, 2);
      const double v = std::ldexp(m, full ? Pick(g, 2092) - 1074 : Pick(g, 800) - 400);  // finite
      return Pick(g, 2) ? -v : v;
    };
    const double x = draw();
    const double y = Pick(g, 4) == 0 ? -x * (1 + std::ldexp(1.0, -Pick(g, 60))) : draw();
    for (char op : {'+', '-', '*', '/', 's'}) {
      const double a = op == 's' ? std::fabs(x) : x;
      if (op == '/' && y == 0.0) continue;
      const Interval A(a), B(y);
      const Interval r = op == '+' ? A + B : op == '-' ? A - B : op == '*' ? A * B : op == '/' ? A / B : Sqrt(A);
      const double dn = Directed(FE_DOWNWARD, a, y, op), up = Directed(FE_UPWARD, a, y, op);
      ASSERT_LE(r.lo(), dn) << op << " " << a << " " << y;
      ASSERT_GE(r.hi(), up) << op << " " << a << " " << y;
      EXPECT_GE(r.lo(), std::nextafter(dn, -kInf)) << op << " " << a << " " << y;
      EXPECT_LE(r.hi(), std::nextafter(up, kInf)) << op << " " << a << " " << y;
      ++n;
      if (!full) {
        ++ordinary;
        identical += r.lo() == dn && r.hi() == up;
      }
    }
  }
  EXPECT_GE(n, 10000);
  EXPECT_EQ(identical, ordinary);
  // Regression: a product this close to DBL_MAX made Dekker's partial
  // product overflow, and the inexact result was taken as exact.
  const double x = 0x1.62de2f0d62954p+960, y = 0x1.715ab5cbff93ep+63;
  const Interval p = Interval(x) * Interval(y);
  EXPECT_LE(p.lo(), Directed(FE_DOWNWARD, x, y, '*'));
  EXPECT_GE(p.hi(), Directed(FE_UPWARD, x, y, '*'));
}

// The inline operators (interval.hpp) against the out-of-line Boost.Interval
// formulation they replaced (interval::reference), bit for bit: both bounds
// and emptiness, on random intervals of every scale and on edge operands
// (infinities, signed zeros, denormals, values near overflow, half-lines).
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

::testing::AssertionResult SameInterval(const Interval& got, const Interval& want) {
  if (got.IsEmpty() == want.IsEmpty() && SameBits(got.lo(), want.lo()) && SameBits(got.hi(), want.hi())) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "inline " << got.ToString() << " (" << got.lo() << ", " << got.hi()
                                       << ") != reference " << want.ToString() << " (" << want.lo() << ", " << want.hi()
                                       << ")";
}

Interval EdgeInterval(Gen& g) {
  constexpr double kMax = std::numeric_limits<double>::max();
  constexpr double kDen = std::numeric_limits<double>::denorm_min();
  constexpr double kMinNormal = std::numeric_limits<double>::min();
  const double v[] = {0.0,       -0.0,        kDen,      -kDen,         3 * kDen, kMinNormal, -kMinNormal,
                      1e-300,    -1e-300,     1e-160,    1e290,         -1e290,   1e300,      -1e300,
                      kMax,      -kMax,       kInf,      -kInf,         1.0,      -1.0,       0.1,
                      -0.1,      1.0 / 3.0,   kPi,       -kPi,          1e16,     -1e16,      4503599627370497.0,
                      0x1p-1022, 0x1.8p-1070, 0x1p+1023, -0x1.fffp+1022};
  const int n = static_cast<int>(std::size(v));
  double a = v[Pick(g, n)], b = v[Pick(g, n)];
  if (Pick(g, 4) == 0) a = RandomInterval(g).lo();  // mix edge and ordinary bounds
  if (a > b) std::swap(a, b);
  return Interval(a, b);
}

TEST(IntervalProperty, InlineOperatorsMatchReferenceBitForBit) {
  Gen g(16);
  int n = 0;
  for (int i = 0; i < 200000; ++i) {
    const int kind = Pick(g, 3);
    const Interval X = kind == 0 ? RandomInterval(g) : EdgeInterval(g);
    const Interval Y = kind == 2 ? RandomInterval(g) : EdgeInterval(g);
    const Interval Xe = Pick(g, 50) == 0 ? Interval::Empty() : X;  // empty operands too
    const std::string what = "X=" + Xe.ToString() + " Y=" + Y.ToString();
    ASSERT_TRUE(SameInterval(Xe + Y, reference::Add(Xe, Y))) << "+ " << what;
    ASSERT_TRUE(SameInterval(Xe - Y, reference::Sub(Xe, Y))) << "- " << what;
    ASSERT_TRUE(SameInterval(Xe * Y, reference::Mul(Xe, Y))) << "* " << what;
    ASSERT_TRUE(SameInterval(Y * Xe, reference::Mul(Y, Xe))) << "* " << what;
    ASSERT_TRUE(SameInterval(Xe / Y, reference::Div(Xe, Y))) << "/ " << what;
    ASSERT_TRUE(SameInterval(Y / Xe, reference::Div(Y, Xe))) << "/ " << what;
    ASSERT_TRUE(SameInterval(Sqr(Xe), reference::Sqr(Xe))) << "sqr " << what;
    ASSERT_TRUE(SameInterval(Sqrt(Xe), reference::Sqrt(Xe))) << "sqrt " << what;
    ASSERT_TRUE(SameInterval(Sqrt(Y), reference::Sqrt(Y))) << "sqrt " << what;
    n += 9;
  }
  EXPECT_GE(n, 1000000);
  // Hand-picked: 0 * inf widens to the whole line in both, inf - inf too,
  // and the denormal products that the fma residual cannot tell.
  EXPECT_TRUE(
      SameInterval(Interval(0.0, 1.0) * Interval(1.0, kInf), reference::Mul(Interval(0.0, 1.0), Interval(1.0, kInf))));
  EXPECT_TRUE(SameInterval(Interval(-1.0, 0.0) * Interval(-kInf, kInf), Interval::Entire()));
  EXPECT_TRUE(SameInterval(Interval(kInf) - Interval(kInf), reference::Sub(Interval(kInf), Interval(kInf))));
  const Interval d(std::numeric_limits<double>::denorm_min(), 1e-300);
  EXPECT_TRUE(SameInterval(d * d, reference::Mul(d, d)));
  EXPECT_TRUE(SameInterval(d / Interval(1e300), reference::Div(d, Interval(1e300))));
  EXPECT_TRUE(SameInterval(Interval(-0.0, 4.0) / Interval(-0.0, 2.0),
                           reference::Div(Interval(-0.0, 4.0), Interval(-0.0, 2.0))));
  EXPECT_TRUE(SameInterval(Sqrt(Interval(-0.0, 2.0)), reference::Sqrt(Interval(-0.0, 2.0))));
}

// Scale(k, x), the product of a point and an interval without the general
// case analysis, is Interval(k) * x bit for bit (points of every sign, zeros
// of both signs, infinities, denormals; empty and edge intervals).
TEST(IntervalProperty, ScaleMatchesThePointProductBitForBit) {
  Gen g(17);
  const double special[] = {0.0,     -0.0,  1.0,   -1.0, kInf, -kInf, std::numeric_limits<double>::denorm_min(),
                            -1e-300, 1e300, -1e300};
  int n = 0;
  for (int i = 0; i < 200000; ++i) {
    const Interval X = Pick(g, 2) == 0 ? RandomInterval(g) : EdgeInterval(g);
    const Interval Xe = Pick(g, 50) == 0 ? Interval::Empty() : X;
    const Interval P = Pick(g, 4) == 0 ? EdgeInterval(g) : RandomInterval(g);
    const double k = Pick(g, 8) == 0 ? special[Pick(g, 10)] : (Pick(g, 2) ? P.lo() : P.hi());
    if (std::isnan(k)) continue;
    ASSERT_TRUE(SameInterval(Scale(k, Xe), Interval(k) * Xe)) << "k=" << k << " X=" << Xe.ToString();
    ++n;
  }
  EXPECT_GE(n, 150000);
  EXPECT_THROW(Scale(std::nan(""), Interval(1.0)), std::invalid_argument);
}

// Widen(x, r) is x + Interval::Around(0, r) bit for bit (radii 0, tiny,
// ordinary, huge and infinite; empty and edge intervals), and refuses what
// Around refuses.
TEST(IntervalProperty, WidenMatchesAddingAroundZeroBitForBit) {
  Gen g(18);
  const double radii[] = {0.0, std::numeric_limits<double>::denorm_min(), 1e-300, 1e300, kInf};
  for (int i = 0; i < 200000; ++i) {
    const Interval X = Pick(g, 2) == 0 ? RandomInterval(g) : EdgeInterval(g);
    const Interval Xe = Pick(g, 50) == 0 ? Interval::Empty() : X;
    const double r = Pick(g, 8) == 0 ? radii[Pick(g, 5)] : std::fabs(RandomInterval(g).hi());
    ASSERT_TRUE(SameInterval(Widen(Xe, r), Xe + Interval::Around(0.0, r))) << "r=" << r << " X=" << Xe.ToString();
  }
  EXPECT_THROW(Widen(Interval(1.0), -1.0), std::invalid_argument);
  EXPECT_THROW(Widen(Interval(1.0), std::nan("")), std::invalid_argument);
}

TEST(IntervalHand, Arithmetic) {
  EXPECT_TRUE(Tight(Interval(1, 2) + Interval(3, 4), 4, 6));
  EXPECT_TRUE(Tight(Interval(1, 2) - Interval(3, 4), -3, -1));
  EXPECT_TRUE(Tight(Interval(1, 2) * Interval(-3, 4), -6, 8));
  EXPECT_TRUE(Tight(Interval(-2, -1) * Interval(-3, 4), -8, 6));
  EXPECT_TRUE(Tight(Interval(-2, 3) * Interval(-5, 4), -15, 12));
  EXPECT_TRUE(Tight(Interval(2, 4) / Interval(-2, -1), -4, -1));
  EXPECT_EQ(-Interval(1, 2), Interval(-2, -1));  // negation is exact
  // 0.1 + 0.2 = 0.30000000000000001665... lies strictly between the double
  // 0.3 (= 0.29999999999999998890) and its successor.
  EXPECT_TRUE(Tight(Interval(0.1) + Interval(0.2), 0.3, std::nextafter(0.3, 1.0)));
  EXPECT_TRUE(Tight(Interval(1.0) / Interval(3.0), 0x1.5555555555555p-2, 0x1.5555555555556p-2));
  // sqrt(2) = 1.41421356237309504880... lies between these two doubles.
  EXPECT_TRUE(Tight(Sqrt(Interval(2.0)), 0x1.6a09e667f3bccp0, 0x1.6a09e667f3bcdp0));
  EXPECT_TRUE(Tight(Interval::Around(1.0, 0.5), 0.5, 1.5));
  // Exact zeros stay exact, so non-negative results stay non-negative
  // (regression: ulp-outward rounding made 0 + 0 = [-5e-324, 5e-324]).
  EXPECT_EQ((Interval(0, 1) + Interval(0, 1)).lo(), 0.0);
  EXPECT_EQ((Interval(0, 1) * Interval(0, 1)).lo(), 0.0);
  EXPECT_EQ((Sqr(Interval(-1, 2)) + Sqr(Interval(0, 3))).lo(), 0.0);
  EXPECT_EQ(Sqrt(Interval(0, 4)).lo(), 0.0);
  EXPECT_EQ(Interval(3) + Interval(0.0), Interval(3));
  EXPECT_EQ(Interval(3) - Interval(0.0), Interval(3));
  EXPECT_TRUE(Tight(Interval(1) / (Interval(0, 1) + Interval(0, 1)), 0.5, kInf));
  // The library leaves the caller's round-to-nearest mode in place.
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
}

TEST(IntervalHand, DivisionByZeroContaining) {
  EXPECT_TRUE(Tight(Interval(1, 2) / Interval(0, 1), 1, kInf));
  EXPECT_TRUE(Tight(Interval(1, 2) / Interval(-1, 0), -kInf, -1));
  EXPECT_TRUE(Tight(Interval(-2, -1) / Interval(0, 1), -kInf, -1));
  EXPECT_TRUE(Tight(Interval(0, 2) / Interval(0, 1), 0, kInf));
  EXPECT_EQ(Interval(1, 2) / Interval(-1, 1), Interval::Entire());
  EXPECT_EQ(Interval(0, 1) / Interval(-1, 1), Interval::Entire());
  const SplitQuotient q = DivideSplit(Interval(1, 2), Interval(-1, 1));
  EXPECT_TRUE(Tight(q.first, -kInf, -1));
  ASSERT_TRUE(q.second.has_value());
  EXPECT_TRUE(Tight(*q.second, 1, kInf));
  const SplitQuotient n = DivideSplit(Interval(-4, -2), Interval(-1, 2));
  EXPECT_TRUE(Tight(n.first, -kInf, -1));
  ASSERT_TRUE(n.second.has_value());
  EXPECT_TRUE(Tight(*n.second, 2, kInf));
  const SplitQuotient one = DivideSplit(Interval(1, 2), Interval(0, 1));
  EXPECT_TRUE(Tight(one.first, 1, kInf));
  EXPECT_FALSE(one.second.has_value());
  EXPECT_EQ(DivideSplit(Interval(0, 1), Interval(-1, 1)).first, Interval::Entire());
  EXPECT_FALSE(DivideSplit(Interval(0, 1), Interval(-1, 1)).second.has_value());
  // [0, 0] denominators: the quotient set is empty.
  EXPECT_TRUE((Interval(1, 2) / Interval(0.0)).IsEmpty());
  EXPECT_TRUE((Interval(0.0) / Interval(0.0)).IsEmpty());
  EXPECT_TRUE((Interval::Entire() / Interval(-0.0, 0.0)).IsEmpty());
  const SplitQuotient z = DivideSplit(Interval(1, 2), Interval(0.0));
  EXPECT_TRUE(z.first.IsEmpty());
  EXPECT_FALSE(z.second.has_value());
  EXPECT_EQ(Interval(0.0) / Interval(-1, 1), Interval(0.0));
}

TEST(IntervalHand, UnboundedNoNaN) {
  EXPECT_EQ(Interval(0, kInf) * Interval(0.0), Interval(0.0));
  EXPECT_EQ(Interval::Entire() * Interval(0, 1), Interval::Entire());
  EXPECT_EQ(Interval(0, kInf) * Interval(0, 1), Interval(0, kInf));
  EXPECT_EQ(Interval(0, kInf) * Interval(-kInf, 0), Interval(-kInf, 0));
  EXPECT_EQ(Interval::Entire() - Interval::Entire(), Interval::Entire());
  EXPECT_EQ(Interval(0, kInf) / Interval(1, kInf), Interval(0, kInf));
  EXPECT_EQ(Sqr(Interval::Entire()), Interval(0, kInf));
  EXPECT_EQ(Sqrt(Interval::Entire()), Interval(0, kInf));
  EXPECT_EQ(Sin(Interval(0, kInf)), Interval(-1, 1));
  EXPECT_EQ(Interval::Entire().Mid(), 0.0);
  // Indeterminate forms (0 * inf, inf - inf) widen to the whole line; they
  // used to come back empty because Boost's empty set also has NaN bounds.
  EXPECT_EQ(Interval(kInf) * Interval(0, 1), Interval::Entire());
  EXPECT_EQ(Interval(kInf) - Interval(kInf), Interval::Entire());
  EXPECT_EQ(Interval(1, kInf) / Interval(kInf), Interval::Entire());
}

TEST(IntervalHand, Trigonometry) {
  const Interval c = Cos(Interval(-0.1, 0.1));
  EXPECT_EQ(c.hi(), 1.0);
  EXPECT_LE(c.lo(), std::cos(0.1));
  EXPECT_GT(c.lo(), std::cos(0.1) - 1e-15);
  const Interval s = Sin(Interval(0, kPi));
  EXPECT_EQ(s.hi(), 1.0);
  EXPECT_LE(s.lo(), 0.0);
  EXPECT_GT(s.lo(), -1e-15);
  EXPECT_EQ(Cos(Interval(kPi - 0.1, kPi + 0.1)).lo(), -1.0);
  EXPECT_EQ(Sin(Interval(-2.0, -1.0)).lo(), -1.0);                   // -pi/2 inside
  EXPECT_LT(Sin(Interval(kPi / 2 + 0.1, kPi / 2 + 0.2)).hi(), 1.0);  // monotone part
  EXPECT_EQ(Cos(Interval(0, 2 * kPi)), Interval(-1, 1));
  EXPECT_EQ(Sin(Interval(-100, 100)), Interval(-1, 1));
  const Interval p = Sin(Interval(0.5));
  EXPECT_TRUE(p.Contains(std::sin(0.5)));
  EXPECT_LT(p.Width(), 1e-15);
}

TEST(IntervalHand, Atan2) {
  // A box containing the origin: [-pi, pi], widened outward.
  const Interval full = Atan2(Interval(-1, 1), Interval(-1, 1));
  EXPECT_LT(full.lo(), -kPi);
  EXPECT_GT(full.hi(), kPi);
  EXPECT_GT(full.lo(), -kPi - 2e-15);
  EXPECT_LT(full.hi(), kPi + 2e-15);
  EXPECT_EQ(Atan2(Interval(0.0), Interval(0.0)), full);
  // Straddling the branch cut (negative x axis).
  EXPECT_EQ(Atan2(Interval(-1, 1), Interval(-2, -1)), full);
  EXPECT_EQ(Atan2(Interval(-1, 0), Interval(-2, -1)), full);
  // Touching the cut from above: [3pi/4, pi].
  const Interval above = Atan2(Interval(0, 1), Interval(-2, -1));
  EXPECT_TRUE(above.Contains(kPi));
  EXPECT_TRUE(above.Contains(0.75 * kPi));
  EXPECT_LT(above.hi(), kPi + 2e-15);
  EXPECT_GT(above.lo(), 0.75 * kPi - 2e-15);
  // Regression: y = -[-1, 0] = [-0.0, 1] used to give [-pi, 2.68], missing pi.
  const Interval neg_zero = Atan2(-Interval(-1, 0), Interval(-2, -1));
  EXPECT_TRUE(neg_zero.Contains(kPi)) << neg_zero.ToString();
  EXPECT_GT(neg_zero.lo(), 2.3);
  const Interval q1 = Atan2(Interval(1.0), Interval(1.0));
  EXPECT_TRUE(q1.Contains(kPi / 4));
  EXPECT_LT(q1.Width(), 1e-15);
  EXPECT_EQ(Atan2(Interval(1, 2), Interval::Entire()), full);
}

TEST(IntervalHand, SetOperationsAndUnary) {
  EXPECT_EQ(Hull(Interval(1, 2), Interval(5, 6)), Interval(1, 6));
  EXPECT_EQ(Hull(Interval::Empty(), Interval(5, 6)), Interval(5, 6));
  EXPECT_EQ(Intersect(Interval(1, 3), Interval(2, 5)), Interval(2, 3));
  EXPECT_EQ(Intersect(Interval(1, 2), Interval(2, 3)), Interval(2.0));
  EXPECT_TRUE(Intersect(Interval(1, 2), Interval(3, 4)).IsEmpty());
  EXPECT_EQ(Abs(Interval(-3, 2)), Interval(0, 3));
  EXPECT_EQ(Abs(Interval(-3, -1)), Interval(1, 3));
  EXPECT_TRUE(Tight(Sqr(Interval(-3, 2)), 0, 9));
  EXPECT_EQ(Sqr(Interval(-3, 2)).lo(), 0.0);
  EXPECT_TRUE(Tight(Sqr(Interval(-3, -2)), 4, 9));
  EXPECT_TRUE(Tight(Sqrt(Interval(-4, 9)), 0, 3));
  EXPECT_TRUE(Sqrt(Interval(-4, -1)).IsEmpty());
  EXPECT_EQ(Interval(-3, 2).Mig(), 0.0);
  EXPECT_EQ(Interval(-3, -1).Mig(), 1.0);
  EXPECT_EQ(Interval(-3, 2).Mag(), 3.0);
}

TEST(IntervalHand, EmptyPropagates) {
  const Interval e = Interval::Empty(), a(1, 2);
  for (const Interval& r :
       {e + a, a + e, e - a, a * e, e * Interval(0.0), e / a, a / e, Sqr(e), Sqrt(e), Abs(e), Sin(e), Cos(e),
        Atan2(e, a), Atan2(a, e), -e, Intersect(e, a), DivideSplit(e, a).first, DivideSplit(a, e).first}) {
    EXPECT_TRUE(r.IsEmpty()) << r.ToString();
  }
  EXPECT_FALSE(DivideSplit(e, a).second.has_value());
  EXPECT_TRUE(a.Contains(e));
  EXPECT_FALSE(e.Contains(a));
  EXPECT_FALSE(e.Contains(0.0));
  EXPECT_EQ(e, Interval::Empty());
  EXPECT_EQ(e.ToString(), "[empty]");
}

TEST(IntervalHand, InvalidInputThrows) {
  EXPECT_THROW(Interval(2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(Interval point(kNaN), std::invalid_argument);
  EXPECT_THROW(Interval(kNaN, 1.0), std::invalid_argument);
  EXPECT_THROW(Interval(0.0, kNaN), std::invalid_argument);
  EXPECT_THROW(Interval::Around(0.0, -1.0), std::invalid_argument);
  EXPECT_THROW(Interval::Around(0.0, kNaN), std::invalid_argument);
  EXPECT_THROW(Interval::Empty().Mid(), std::logic_error);
}

TEST(IntervalHand, Mid) {
  const double big = std::numeric_limits<double>::max();
  EXPECT_EQ(Interval(1, 3).Mid(), 2.0);
  EXPECT_EQ(Interval(-kInf, 5).Mid(), -big);
  EXPECT_EQ(Interval(5, kInf).Mid(), big);
  // Regression: hi - lo overflowed and the midpoint came out as +inf.
  EXPECT_EQ(Interval(-big, big).Mid(), 0.0);
  const Interval wide(-big, 0.75 * big);
  EXPECT_TRUE(wide.Contains(wide.Mid()));
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(Interval(tiny, tiny).Mid(), tiny);
}

}  // namespace
}  // namespace uavsim::core
