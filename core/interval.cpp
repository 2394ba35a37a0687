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
// Directed rounding for + - * / sqrt, saved and restored around every
// operation so that the rest of the program keeps round-to-nearest. The
// core target is compiled with -frounding-math so the compiler keeps the
// rounding-mode changes in order.
using Boost = boost::numeric::interval<
    double, bi::policies<bi::save_state<bi::rounded_arith_std<double>>, bi::checking_base<double>>>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

Boost ToBoost(const Interval& x) { return Boost(x.lo(), x.hi(), true); }

// Two ulps outward: covers the < 1 ulp error of glibc's libm functions.
double Down(double v) {
  return std::nextafter(std::nextafter(v, -kInf), -kInf);
}
double Up(double v) { return std::nextafter(std::nextafter(v, kInf), kInf); }

}  // namespace

Interval MakeUnchecked(double lo, double hi) {
  if (std::isnan(lo) || std::isnan(hi)) return Interval(-kInf, kInf, Interval::Unchecked{});
  return Interval(lo, hi, Interval::Unchecked{});
}

namespace {
Interval FromBoost(const Boost& b) {
  if (bi::checking_base<double>::is_empty(b.lower(), b.upper())) return Interval::Empty();
  return MakeUnchecked(b.lower(), b.upper());
}
}  // namespace

Interval::Interval(double v) : lo_(v), hi_(v) {
  if (std::isnan(v)) throw std::invalid_argument("Interval: point value is NaN");
}

Interval::Interval(double lo, double hi) : lo_(lo), hi_(hi) {
  if (std::isnan(lo) || std::isnan(hi) || lo > hi) {
    std::ostringstream os;
    os << "Interval: invalid bounds [" << lo << ", " << hi << "]";
    throw std::invalid_argument(os.str());
  }
}

Interval Interval::Empty() { return Interval(kInf, -kInf, Unchecked{}); }
Interval Interval::Entire() { return Interval(-kInf, kInf, Unchecked{}); }

Interval Interval::Around(double mid, double radius) {
  if (!(radius >= 0.0)) {
    std::ostringstream os;
    os << "Interval::Around: radius must be >= 0, got " << radius;
    throw std::invalid_argument(os.str());
  }
  return Interval(mid) + Interval(-radius, radius);
}

bool Interval::IsBounded() const {
  return !IsEmpty() && std::isfinite(lo_) && std::isfinite(hi_);
}

bool Interval::Contains(const Interval& other) const {
  if (other.IsEmpty()) return true;
  if (IsEmpty()) return false;
  return lo_ <= other.lo_ && other.hi_ <= hi_;
}

double Interval::Mid() const {
  if (IsEmpty()) throw std::logic_error("Interval::Mid of the empty set");
  if (std::isinf(lo_) && std::isinf(hi_)) return 0.0;
  if (std::isinf(lo_)) return -std::numeric_limits<double>::max();
  if (std::isinf(hi_)) return std::numeric_limits<double>::max();
  return lo_ + 0.5 * (hi_ - lo_);
}

double Interval::Mig() const {
  if (IsEmpty()) return kInf;
  if (lo_ <= 0.0 && hi_ >= 0.0) return 0.0;
  return std::min(std::fabs(lo_), std::fabs(hi_));
}

double Interval::Mag() const {
  if (IsEmpty()) return 0.0;
  return std::max(std::fabs(lo_), std::fabs(hi_));
}

Interval Interval::operator-() const {
  if (IsEmpty()) return *this;
  return Interval(-hi_, -lo_, Unchecked{});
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

Interval operator+(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  return FromBoost(ToBoost(a) + ToBoost(b));
}

Interval operator-(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  return FromBoost(ToBoost(a) - ToBoost(b));
}

Interval operator*(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  // An exact zero times anything (even an unbounded interval) is zero.
  if ((a.lo() == 0.0 && a.hi() == 0.0) || (b.lo() == 0.0 && b.hi() == 0.0)) return Interval(0.0);
  return FromBoost(ToBoost(a) * ToBoost(b));
}

Interval operator/(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  if (b.lo() == 0.0 && b.hi() == 0.0) return Interval::Empty();
  if (a.lo() == 0.0 && a.hi() == 0.0) return Interval(0.0);
  return FromBoost(ToBoost(a) / ToBoost(b));
}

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

Interval Sqr(const Interval& x) {
  if (x.IsEmpty()) return x;
  return FromBoost(boost::numeric::square(ToBoost(x)));
}

Interval Sqrt(const Interval& x) {
  if (x.IsEmpty() || x.hi() < 0.0) return Interval::Empty();
  Interval nonneg = MakeUnchecked(std::max(0.0, x.lo()), x.hi());
  return FromBoost(boost::numeric::sqrt(ToBoost(nonneg)));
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
  double lo = std::min(std::cos(x.lo()), std::cos(x.hi()));
  double hi = std::max(std::cos(x.lo()), std::cos(x.hi()));
  lo = Down(lo);
  hi = Up(hi);
  if (HitsLattice(x.lo(), x.hi(), 0.0, 2.0 * kPi)) hi = 1.0;
  if (HitsLattice(x.lo(), x.hi(), kPi, 2.0 * kPi)) lo = -1.0;
  return MakeUnchecked(std::max(-1.0, lo), std::min(1.0, hi));
}

Interval Sin(const Interval& x) {
  if (x.IsEmpty()) return x;
  if (!x.IsBounded() || x.Width() >= 2.0 * kPi) return Interval(-1.0, 1.0);
  double lo = std::min(std::sin(x.lo()), std::sin(x.hi()));
  double hi = std::max(std::sin(x.lo()), std::sin(x.hi()));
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
  const double c[4] = {std::atan2(y.lo(), x.lo()), std::atan2(y.lo(), x.hi()),
                       std::atan2(y.hi(), x.lo()), std::atan2(y.hi(), x.hi())};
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
