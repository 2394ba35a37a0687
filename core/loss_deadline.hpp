// The adaptive deadline after which a silent peer is declared lost: an agent
// whose state k+1 has not come (world side), or a world whose next tick has
// not come (agent side). A fixed deadline cannot be both short (a killed
// agent noticed quickly while steps take milliseconds) and safe (a loaded
// machine where 64 live agents take seconds per step: with a fixed 2 s,
// three live agents were declared lost). So the deadline follows the step
// latency the caller measures:
//
//   deadline_s = clamp(factor * slowest of the last window_steps latencies,
//                      floor_s, ceiling_s)
//
// When runs go fast it is floor_s; when the machine slows down it grows
// with the slowest recent step, at once (a max, not an average, so one slow
// step raises it before the next one); it shrinks back as slow steps leave
// the window. Latencies are wall-clock seconds measured by the caller (core
// reads no clock). Only completed steps are observed: the step a peer died
// in never stretches its own deadline.
//
// Bad input: a configuration with floor_s <= 0, factor < 1, ceiling_s <
// floor_s, window_steps == 0 or a non-finite value, and a negative or
// non-finite latency, throw std::invalid_argument naming the value.
#pragma once

#include <cstddef>
#include <vector>

namespace uavsim::core {

struct LossDeadlineConfig {
  double floor_s = 1.5;           // deadline while steps are fast; > 0
  double factor = 10.0;           // times the slowest recent step; >= 1
  double ceiling_s = 60.0;        // never longer; >= floor_s
  std::size_t window_steps = 64;  // how many recent steps count; >= 1
};

class LossDeadline {
 public:
  explicit LossDeadline(LossDeadlineConfig config);

  // One completed step (or tick interval) took `latency_s` seconds.
  void Observe(double latency_s);
  // The deadline for the step in progress.
  double deadline_s() const;
  // The slowest latency in the window (0 before any observation).
  double slowest_recent_s() const { return slowest_s_; }
  const LossDeadlineConfig& config() const { return config_; }
  // Latencies in the window (0 before the first completed step).
  std::size_t observed() const { return window_.size(); }

 private:
  LossDeadlineConfig config_;
  std::vector<double> window_;  // ring buffer of the last window_steps latencies
  std::size_t next_ = 0;
  double slowest_s_ = 0.0;
};

}  // namespace uavsim::core
