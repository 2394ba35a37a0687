// Deterministic random numbers for sensor noise and Monte-Carlo perturbation.
//
// xoshiro256++ seeded through splitmix64, with Gaussian samples by the
// Box-Muller transform. Unlike std::normal_distribution the sequence is fixed
// by this file alone, so a run is reproducible bit for bit in any process.
#pragma once

#include <cstdint>

namespace uavsim::core {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);
  // A generator for stream `stream` of run `seed` (e.g. the agent id), with
  // streams statistically independent of one another.
  static Rng ForStream(std::uint64_t seed, std::uint64_t stream);

  std::uint64_t NextU64();
  // Uniform in [0, 1).
  double Uniform();
  // N(0, sigma^2); sigma >= 0 (sigma = 0 returns 0 and still advances).
  double Normal(double sigma);

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// A 64-bit mix of two values, used to derive per-run seeds.
std::uint64_t MixSeed(std::uint64_t a, std::uint64_t b);

}  // namespace uavsim::core
