// Scalar interval arithmetic with guaranteed (outward-rounded) enclosures.
//
// An Interval is a closed set [lo, hi] of reals, possibly unbounded (lo = -inf
// and/or hi = +inf), or the empty set. Arithmetic is carried out by
// Boost.Interval with an outward rounding policy (each bound computed in
// round-to-nearest, then moved one ulp outward), so for every x in X and y
// in Y the exact x op y lies in X op Y. Transcendental functions are evaluated in
// round-to-nearest and then widened outward by two ulps (glibc's sin, cos,
// atan2 are accurate to well under one ulp), and clamped to their true range.
//
// Bad input: constructing [lo, hi] with lo > hi or a NaN bound throws
// std::invalid_argument naming the values. No operation ever yields a NaN
// bound: where IEEE arithmetic would (0 * inf), the result is widened to the
// whole real line, which is still a valid enclosure.
#pragma once

#include <optional>
#include <string>

namespace uavsim::core {

class Interval {
 public:
  // The degenerate interval [0, 0].
  constexpr Interval() = default;
  // The degenerate interval [v, v]. Throws if v is NaN.
  Interval(double v);  // NOLINT(google-explicit-constructor): points are intervals.
  // [lo, hi]. Throws std::invalid_argument if lo > hi or either is NaN.
  Interval(double lo, double hi);

  static Interval Empty();
  static Interval Entire();
  // [mid - radius, mid + radius]; radius must be >= 0.
  static Interval Around(double mid, double radius);

  double lo() const { return lo_; }
  double hi() const { return hi_; }
  bool IsEmpty() const { return lo_ > hi_; }
  bool IsBounded() const;
  bool Contains(double v) const { return lo_ <= v && v <= hi_; }
  bool Contains(const Interval& other) const;
  // Midpoint; 0 for the whole line, the finite bound +- max for half-lines.
  // Throws std::logic_error on the empty set.
  double Mid() const;
  double Width() const { return hi_ - lo_; }
  double Radius() const { return 0.5 * Width(); }
  // Smallest and largest absolute value of the members.
  double Mig() const;
  double Mag() const;

  Interval operator-() const;
  Interval& operator+=(const Interval& o);
  Interval& operator-=(const Interval& o);
  Interval& operator*=(const Interval& o);
  Interval& operator/=(const Interval& o);

  std::string ToString() const;

 private:
  struct Unchecked {};
  Interval(double lo, double hi, Unchecked) : lo_(lo), hi_(hi) {}
  friend Interval MakeUnchecked(double lo, double hi);

  double lo_ = 0.0;
  double hi_ = 0.0;
};

Interval operator+(const Interval& a, const Interval& b);
Interval operator-(const Interval& a, const Interval& b);
Interval operator*(const Interval& a, const Interval& b);
// Division. If b contains zero the result is the hull of the true quotient
// set: a half-line or the whole line; if b is exactly {0} the quotient set is
// empty and so is the result.
Interval operator/(const Interval& a, const Interval& b);
bool operator==(const Interval& a, const Interval& b);
inline bool operator!=(const Interval& a, const Interval& b) { return !(a == b); }

// The quotient set a / b as up to two disjoint intervals (extended division):
// e.g. [1, 2] / [-1, 1] = (-inf, -1] and [1, +inf).
struct SplitQuotient {
  Interval first;
  std::optional<Interval> second;
};
SplitQuotient DivideSplit(const Interval& a, const Interval& b);

Interval Sqr(const Interval& x);
// Square root of the non-negative part; empty if x is entirely negative.
Interval Sqrt(const Interval& x);
Interval Abs(const Interval& x);
Interval Sin(const Interval& x);
Interval Cos(const Interval& x);
// Enclosure of atan2(y, x) over the box y x x, within [-pi, pi]. If the box
// touches the origin or straddles the branch cut (negative x axis), the
// result is [-pi, pi].
Interval Atan2(const Interval& y, const Interval& x);
// Smallest interval containing both.
Interval Hull(const Interval& a, const Interval& b);
Interval Intersect(const Interval& a, const Interval& b);

}  // namespace uavsim::core
