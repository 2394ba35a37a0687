#include "core/interval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <boost/numeric/interval.hpp>

namespace uavsim::core {
namespace {

namespace bi = boost::numeric::interval_lib;

// The rounding of the inline operators (interval.hpp) as a Boost.Interval
// policy, for the reference formulation, DivideSplit and division by an
// interval that contains zero. Switching the rounding mode around every
// operation (rounded_arith_std) measured about ten times slower on x86-64
// and would affect arithmetic outside this file under -O2.
// The policy keeps the rounding as it was before the operators were inlined
// (branches on the error sign), so that the reference is independent of the
// inline operators' selects.
using interval_rounding::AddError;
using interval_rounding::DivError;
using interval_rounding::MulError;
using interval_rounding::NextDown;
using interval_rounding::NextUp;
using interval_rounding::SqrtError;

inline double Lower(double r, int err) { return err == 0 || err == 1 ? r : NextDown(r); }
inline double Upper(double r, int err) { return err == 0 || err == -1 ? r : NextUp(r); }

struct OutwardUlp {
  void init() {}
  template <class U>
  double conv_down(const U& v) {
    return static_cast<double>(v);
  }
  template <class U>
  double conv_up(const U& v) {
    return static_cast<double>(v);
  }
  double add_down(double x, double y) {
    const double r = x + y;
    return Lower(r, AddError(x, y, r));
  }
  double add_up(double x, double y) {
    const double r = x + y;
    return Upper(r, AddError(x, y, r));
  }
  double sub_down(double x, double y) { return add_down(x, -y); }
  double sub_up(double x, double y) { return add_up(x, -y); }
  double mul_down(double x, double y) {
    const double r = x * y;
    return Lower(r, MulError(x, y, r));
  }
  double mul_up(double x, double y) {
    const double r = x * y;
    return Upper(r, MulError(x, y, r));
  }
  double div_down(double x, double y) {
    const double q = x / y;
    return Lower(q, DivError(x, y, q));
  }
  double div_up(double x, double y) {
    const double q = x / y;
    return Upper(q, DivError(x, y, q));
  }
  double median(double x, double y) { return (x + y) / 2; }
  double sqrt_down(double x) {
    const double r = std::sqrt(x);
    return std::max(0.0, Lower(r, SqrtError(x, r)));
  }
  double sqrt_up(double x) {
    const double r = std::sqrt(x);
    return Upper(r, SqrtError(x, r));
  }
  double int_down(double x) { return std::floor(x); }
  double int_up(double x) { return std::ceil(x); }
};

using Boost = boost::numeric::interval<double, bi::policies<OutwardUlp, bi::checking_base<double>>>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

Boost ToBoost(const Interval& x) { return Boost(x.lo(), x.hi(), true); }

// Two ulps outward: covers the < 1 ulp error of glibc's libm functions.
double Down(double v) { return NextDown(NextDown(v)); }
double Up(double v) { return NextUp(NextUp(v)); }

}  // namespace

Interval MakeUnchecked(double lo, double hi) {
  if (std::isnan(lo) || std::isnan(hi)) return Interval(-kInf, kInf, Interval::Unchecked{});
  return Interval(lo, hi, Interval::Unchecked{});
}

namespace {
Interval FromBoost(const Boost& b) {
  // Boost marks both 0 * inf (and inf - inf) and its own empty set with NaN
  // bounds. Every call site rules out empty inputs, [0, 0] divisors and
  // negative square roots first, so a NaN here always comes from an
  // indeterminate form and must widen to the whole line, not become empty.
  if (std::isnan(b.lower()) || std::isnan(b.upper())) return Interval::Entire();
  if (bi::checking_base<double>::is_empty(b.lower(), b.upper())) return Interval::Empty();
  return MakeUnchecked(b.lower(), b.upper());
}
}  // namespace

void Interval::ThrowNaNPoint() { throw std::invalid_argument("Interval: point value is NaN"); }

void Interval::ThrowBadBounds(double lo, double hi) {
  std::ostringstream os;
  os << "Interval: invalid bounds [" << lo << ", " << hi << "]";
  throw std::invalid_argument(os.str());
}

void Interval::ThrowMidOfEmpty() { throw std::logic_error("Interval::Mid of the empty set"); }

double Interval::MidUnbounded() const {
  if (std::isinf(lo_) && std::isinf(hi_)) return 0.0;
  if (std::isinf(lo_)) return -std::numeric_limits<double>::max();
  return std::numeric_limits<double>::max();
}

void Interval::ThrowBadRadius(double radius) {
  std::ostringstream os;
  os << "Interval::Around: radius must be >= 0, got " << radius;
  throw std::invalid_argument(os.str());
}

bool Interval::Contains(const Interval& other) const {
  if (other.IsEmpty()) return true;
  if (IsEmpty()) return false;
  return lo_ <= other.lo_ && other.hi_ <= hi_;
}

Interval& Interval::operator+=(const Interval& o) { return *this = *this + o; }
Interval& Interval::operator-=(const Interval& o) { return *this = *this - o; }
Interval& Interval::operator*=(const Interval& o) { return *this = *this * o; }
Interval& Interval::operator/=(const Interval& o) { return *this = *this / o; }

std::string Interval::ToString() const {
  if (IsEmpty()) return "[empty]";
  std::ostringstream os;
  os.precision(17);
  os << "[" << lo_ << ", " << hi_ << "]";
  return os.str();
}

namespace interval_rounding {
Interval DivideByZeroContaining(const Interval& a, const Interval& b) { return FromBoost(ToBoost(a) / ToBoost(b)); }
}  // namespace interval_rounding

namespace reference {

Interval Add(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  return FromBoost(ToBoost(a) + ToBoost(b));
}

Interval Sub(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  return FromBoost(ToBoost(a) - ToBoost(b));
}

Interval Mul(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  // An exact zero times anything (even an unbounded interval) is zero.
  if ((a.lo() == 0.0 && a.hi() == 0.0) || (b.lo() == 0.0 && b.hi() == 0.0)) return Interval(0.0);
  return FromBoost(ToBoost(a) * ToBoost(b));
}

Interval Div(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  if (b.lo() == 0.0 && b.hi() == 0.0) return Interval::Empty();
  if (a.lo() == 0.0 && a.hi() == 0.0) return Interval(0.0);
  return FromBoost(ToBoost(a) / ToBoost(b));
}

Interval Sqr(const Interval& x) {
  if (x.IsEmpty()) return x;
  return FromBoost(boost::numeric::square(ToBoost(x)));
}

Interval Sqrt(const Interval& x) {
  if (x.IsEmpty() || x.hi() < 0.0) return Interval::Empty();
  Interval nonneg = MakeUnchecked(std::max(0.0, x.lo()), x.hi());
  return FromBoost(boost::numeric::sqrt(ToBoost(nonneg)));
}

}  // namespace reference

bool operator==(const Interval& a, const Interval& b) {
  if (a.IsEmpty() && b.IsEmpty()) return true;
  return a.lo() == b.lo() && a.hi() == b.hi();
}

SplitQuotient DivideSplit(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty() || (b.lo() == 0.0 && b.hi() == 0.0)) {
    return {Interval::Empty(), std::nullopt};
  }
  if (!(b.lo() < 0.0 && b.hi() > 0.0) || a.Contains(0.0)) return {a / b, std::nullopt};
  bool two = false;
  Boost first = bi::division_part1(ToBoost(a), ToBoost(b), two);
  SplitQuotient out{FromBoost(first), std::nullopt};
  if (two) out.second = FromBoost(bi::division_part2(ToBoost(a), ToBoost(b)));
  return out;
}

Interval Abs(const Interval& x) {
  if (x.IsEmpty()) return x;
  return MakeUnchecked(x.Mig(), x.Mag());
}

namespace {
// True if some integer n has n*period + phase in [lo, hi], tested with a
// margin so that rounding in lo/period can only add extrema, never lose one.
bool HitsLattice(double lo, double hi, double phase, double period) {
  const double a = (lo - phase) / period;
  const double b = (hi - phase) / period;
  const double margin = 1e-12 * std::max({1.0, std::fabs(a), std::fabs(b)});
  return std::floor(b + margin) >= std::ceil(a - margin);
}
}  // namespace

Interval Cos(const Interval& x) {
  if (x.IsEmpty()) return x;
  if (!x.IsBounded() || x.Width() >= 2.0 * kPi) return Interval(-1.0, 1.0);
  // Each bound's cosine once (libm calls are not merged under -fmath-errno).
  const double c_lo = std::cos(x.lo()), c_hi = std::cos(x.hi());
  double lo = std::min(c_lo, c_hi);
  double hi = std::max(c_lo, c_hi);
  lo = Down(lo);
  hi = Up(hi);
  if (HitsLattice(x.lo(), x.hi(), 0.0, 2.0 * kPi)) hi = 1.0;
  if (HitsLattice(x.lo(), x.hi(), kPi, 2.0 * kPi)) lo = -1.0;
  return MakeUnchecked(std::max(-1.0, lo), std::min(1.0, hi));
}

Interval Sin(const Interval& x) {
  if (x.IsEmpty()) return x;
  if (!x.IsBounded() || x.Width() >= 2.0 * kPi) return Interval(-1.0, 1.0);
  const double s_lo = std::sin(x.lo()), s_hi = std::sin(x.hi());
  double lo = std::min(s_lo, s_hi);
  double hi = std::max(s_lo, s_hi);
  lo = Down(lo);
  hi = Up(hi);
  if (HitsLattice(x.lo(), x.hi(), 0.5 * kPi, 2.0 * kPi)) hi = 1.0;
  if (HitsLattice(x.lo(), x.hi(), -0.5 * kPi, 2.0 * kPi)) lo = -1.0;
  return MakeUnchecked(std::max(-1.0, lo), std::min(1.0, hi));
}

Interval Atan2(const Interval& y, const Interval& x) {
  if (x.IsEmpty() || y.IsEmpty()) return Interval::Empty();
  const Interval full_wide = MakeUnchecked(Down(-kPi), Up(kPi));
  if (x.Contains(0.0) && y.Contains(0.0)) return full_wide;
  // Straddles the negative x axis (the branch cut at +-pi).
  if (x.lo() < 0.0 && y.lo() < 0.0 && y.hi() >= 0.0) return full_wide;
  // Unbounded boxes: the corner argument below needs finite corners.
  if (!x.IsBounded() || !y.IsBounded()) return full_wide;
  // For a box that avoids the origin and the cut, the extreme angles are
  // attained at its corners.
  // A bound of -0.0 is the real number 0, whose angle behind the origin is
  // +pi; std::atan2(-0.0, x < 0) would give -pi and lose the true value.
  const double ylo = y.lo() == 0.0 ? 0.0 : y.lo();
  const double yhi = y.hi() == 0.0 ? 0.0 : y.hi();
  const double c[4] = {std::atan2(ylo, x.lo()), std::atan2(ylo, x.hi()), std::atan2(yhi, x.lo()),
                       std::atan2(yhi, x.hi())};
  const double lo = *std::min_element(c, c + 4);
  const double hi = *std::max_element(c, c + 4);
  return MakeUnchecked(Down(lo), Up(hi));
}

Interval Hull(const Interval& a, const Interval& b) {
  if (a.IsEmpty()) return b;
  if (b.IsEmpty()) return a;
  return MakeUnchecked(std::min(a.lo(), b.lo()), std::max(a.hi(), b.hi()));
}

Interval Intersect(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  const double lo = std::max(a.lo(), b.lo());
  const double hi = std::min(a.hi(), b.hi());
  if (lo > hi) return Interval::Empty();
  return MakeUnchecked(lo, hi);
}

}  // namespace uavsim::core
