#include "core/loss_deadline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace uavsim::core {

namespace {

void Require(bool ok, const char* what, double value) {
  if (!ok) throw std::invalid_argument(std::string("LossDeadline: ") + what + " (got " + std::to_string(value) + ")");
}

}  // namespace

LossDeadline::LossDeadline(LossDeadlineConfig config) : config_(config) {
  Require(std::isfinite(config_.floor_s) && config_.floor_s > 0.0, "floor_s must be finite and > 0", config_.floor_s);
  Require(std::isfinite(config_.factor) && config_.factor >= 1.0, "factor must be finite and >= 1", config_.factor);
  Require(std::isfinite(config_.ceiling_s) && config_.ceiling_s >= config_.floor_s,
          "ceiling_s must be finite and >= floor_s", config_.ceiling_s);
  Require(config_.window_steps >= 1, "window_steps must be >= 1", static_cast<double>(config_.window_steps));
  window_.reserve(config_.window_steps);
}

void LossDeadline::Observe(double latency_s) {
  Require(std::isfinite(latency_s) && latency_s >= 0.0, "a latency must be finite and >= 0", latency_s);
  if (window_.size() < config_.window_steps) {
    window_.push_back(latency_s);
    slowest_s_ = std::max(slowest_s_, latency_s);
    return;
  }
  const double leaving = window_[next_];
  window_[next_] = latency_s;
  next_ = (next_ + 1) % window_.size();
  if (latency_s >= slowest_s_) {
    slowest_s_ = latency_s;
  } else if (leaving >= slowest_s_) {
    // The maximum left the window: a rescan of at most window_steps values.
    slowest_s_ = *std::max_element(window_.begin(), window_.end());
  }
}

double LossDeadline::deadline_s() const {
  return std::clamp(config_.factor * slowest_s_, config_.floor_s, config_.ceiling_s);
}

}  // namespace uavsim::core
