// Rng: the exact sequence (pinned, and checked against a transcription of the
// published splitmix64 / xoshiro256++ reference code), stream separation and
// the statistics of Uniform and Normal.
//
// Recorded runs are replayed from their seed, so ANY change to the values
// pinned here breaks reproducibility: do not "update the constants" without
// a deliberate, announced format change.
#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

namespace uavsim::core {
namespace {

// Reference implementation, transcribed from Vigna's splitmix64.c and
// xoshiro256plusplus.c (prng.di.unimi.it); deliberately independent of rng.cpp.
struct Reference {
  std::uint64_t s[4];
  static std::uint64_t SplitMix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  explicit Reference(std::uint64_t seed) {
    for (auto& v : s) v = SplitMix64(seed);
  }
  Reference(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d) : s{a, b, c, d} {}
  std::uint64_t Next() {
    const std::uint64_t result = Rotl(s[0] + s[3], 23) + s[0];
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = Rotl(s[3], 45);
    return result;
  }
};

TEST(RngReference, ReferenceMatchesPublishedValues) {
  std::uint64_t x = 0;
  EXPECT_EQ(Reference::SplitMix64(x), 0xe220a8397b1dcdafULL);  // splitmix64 seeded 0
  EXPECT_EQ(Reference::SplitMix64(x), 0x6e789e6aa1b965f4ULL);
  // By hand: state {1, 2, 3, 4} gives rotl(1 + 4, 23) + 1 = 5 * 2^23 + 1.
  Reference r(1, 2, 3, 4);
  EXPECT_EQ(r.Next(), 41943041ULL);
}

TEST(RngReference, MatchesReferenceForManySeeds) {
  for (std::uint64_t seed : {0ULL, 1ULL, 42ULL, 0x123456789abcdefULL, ~0ULL}) {
    Rng rng(seed);
    Reference ref(seed);
    for (int i = 0; i < 10000; ++i) ASSERT_EQ(rng.NextU64(), ref.Next()) << seed << " @" << i;
  }
}

TEST(RngPinned, Rng42FirstValues) {
  Rng rng(42);
  const std::uint64_t expected[] = {0xd0764d4f4476689fULL, 0x519e4174576f3791ULL, 0xfbe07cfb0c24ed8cULL,
                                    0xb37d9f600cd835b8ULL, 0xcb231c3874846a73ULL, 0x968d9f004e50de7dULL};
  for (std::uint64_t e : expected) EXPECT_EQ(rng.NextU64(), e);
}

TEST(RngPinned, StreamsAndDerivedValues) {
  EXPECT_EQ(MixSeed(42, 0), 0xf54432a675544cc7ULL);
  EXPECT_EQ(MixSeed(42, 1), 0x42051c5ba9daf2bbULL);
  EXPECT_EQ(Rng::ForStream(42, 0).NextU64(), 0xaa55dd2c792a1b3dULL);
  EXPECT_EQ(Rng::ForStream(42, 1).NextU64(), 0xcc563b4d83e43164ULL);
  EXPECT_EQ(Rng::ForStream(42, 2).NextU64(), 0x585b5153d661a0fdULL);
  // Uniform is the top 53 bits scaled by 2^-53: exact, so compared exactly.
  Rng u(42);
  EXPECT_EQ(u.Uniform(), static_cast<double>(0xd0764d4f4476689fULL >> 11) * 0x1.0p-53);
  EXPECT_EQ(u.Uniform(), 0.31882104006166112);
  // Normal goes through libm (log, sin, cos): pinned to 1e-12, not bits.
  // (Cross-checked with an independent Box-Muller evaluation in Python.)
  Rng n(42);
  EXPECT_NEAR(n.Normal(1.0), -0.76899305382100613, 1e-12);
  EXPECT_NEAR(n.Normal(1.0), 1.6661184587141999, 1e-12);  // the Box-Muller spare
  EXPECT_NEAR(n.Normal(2.0), -1.7368922149404908, 1e-12);
}

TEST(Rng, SameSeedSameSequence) {
  Rng a(2024), b(2024);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.NextU64(), b.NextU64());
    ASSERT_EQ(a.Uniform(), b.Uniform());
    ASSERT_EQ(a.Normal(3.0), b.Normal(3.0));
  }
  Rng c(2025);
  Rng d(2024);
  int same = 0;
  for (int i = 0; i < 1000; ++i) same += c.NextU64() == d.NextU64();
  EXPECT_EQ(same, 0);
}

TEST(Rng, StreamsDiffer) {
  std::set<std::uint64_t> firsts;
  for (std::uint64_t stream = 0; stream < 1000; ++stream) {
    firsts.insert(Rng::ForStream(7, stream).NextU64());
  }
  EXPECT_EQ(firsts.size(), 1000u);
  EXPECT_NE(Rng::ForStream(7, 3).NextU64(), Rng::ForStream(8, 3).NextU64());
  EXPECT_NE(Rng::ForStream(7, 3).NextU64(), Rng(7).NextU64());
  // Neighbouring streams are uncorrelated: |r| within 5 standard errors.
  Rng s0 = Rng::ForStream(7, 0), s1 = Rng::ForStream(7, 1);
  const int n = 100000;
  double sxy = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
  for (int i = 0; i < n; ++i) {
    const double x = s0.Uniform(), y = s1.Uniform();
    sx += x, sy += y, sxy += x * y, sxx += x * x, syy += y * y;
  }
  const double cov = sxy / n - (sx / n) * (sy / n);
  const double r = cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
  EXPECT_LT(std::fabs(r), 5.0 / std::sqrt(n));
}

TEST(Rng, UniformStatistics) {
  Rng rng(99);
  const int n = 100000;
  double sum = 0, sum2 = 0;
  int bins[10] = {};
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u, sum2 += u * u;
    ++bins[static_cast<int>(u * 10)];
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(var, 1.0 / 12, 5 * std::sqrt(1.0 / 180 / n));  // SE^2 = (mu4 - sigma^4) / n = 1 / (180 n)
  double chi2 = 0;
  for (int b : bins) chi2 += (b - n / 10.0) * (b - n / 10.0) / (n / 10.0);
  EXPECT_LT(chi2, 33.7);  // chi-square, 9 dof, p = 1e-4
}

TEST(Rng, NormalStatistics) {
  for (double sigma : {1.0, 2.5, 0.01}) {
    Rng rng(static_cast<std::uint64_t>(sigma * 1000) + 5);
    const int n = 100000;
    std::vector<double> v(n);
    double sum = 0;
    for (double& x : v) sum += (x = rng.Normal(sigma));
    const double mean = sum / n;
    double m2 = 0, m3 = 0, m4 = 0;
    int within1 = 0;
    for (double x : v) {
      const double d = x - mean;
      m2 += d * d, m3 += d * d * d, m4 += d * d * d * d;
      within1 += std::fabs(x) <= sigma;
    }
    m2 /= n, m3 /= n, m4 /= n;
    const double s2 = sigma * sigma;
    EXPECT_NEAR(mean, 0.0, 5 * sigma / std::sqrt(n)) << sigma;
    EXPECT_NEAR(m2, s2, 5 * s2 * std::sqrt(2.0 / (n - 1))) << sigma;            // SE of the variance
    EXPECT_NEAR(m3 / std::pow(m2, 1.5), 0.0, 5 * std::sqrt(6.0 / n)) << sigma;  // skewness
    EXPECT_NEAR(m4 / (m2 * m2), 3.0, 5 * std::sqrt(24.0 / n)) << sigma;         // kurtosis
    const double p = 0.682689492137086;                                         // P(|Z| <= 1)
    EXPECT_NEAR(static_cast<double>(within1) / n, p, 5 * std::sqrt(p * (1 - p) / n)) << sigma;
  }
}

TEST(Rng, NormalZeroSigmaStillAdvances) {
  Rng a(5), b(5);
  EXPECT_EQ(a.Normal(0.0), 0.0);
  EXPECT_EQ(a.Normal(0.0), 0.0);  // the spare: consumes nothing
  b.NextU64();
  b.NextU64();  // one Box-Muller pair draws two uniforms
  EXPECT_EQ(a.NextU64(), b.NextU64());
}

}  // namespace
}  // namespace uavsim::core
