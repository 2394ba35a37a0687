// A wake-up signal shared by a process's DDS listeners and its main loop:
// listeners (DDS threads) Notify() when data, matches or liveliness change;
// the main loop takes what is there, then WaitUntil() the next change or its
// own deadline. No sleeps in loops.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace uavsim::dds {

class Wakeup {
 public:
  using Clock = std::chrono::steady_clock;

  void Notify() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++seq_;
    }
    cv_.notify_all();
  }

  // Returns true if Notify() was called since the previous wait returned,
  // false at the deadline.
  bool WaitUntil(Clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(mutex_);
    const bool notified = cv_.wait_until(lock, deadline, [&] { return seq_ != seen_; });
    seen_ = seq_;
    return notified;
  }

  bool WaitFor(std::chrono::duration<double> timeout) {
    return WaitUntil(Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout));
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t seq_ = 0;
  std::uint64_t seen_ = 0;
};

}  // namespace uavsim::dds
