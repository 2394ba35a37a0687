// Validation of incoming samples at the DDS boundary. A sample from another
// run, about an unknown agent, with a step outside the window the receiver
// expects, with a non-finite number or an out-of-range enum is rejected and
// counted, never passed on to core.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include "uavsim.h"

namespace uavsim::dds {

enum class Reject : std::uint8_t {
  kNonFinite = 0,      // NaN or infinity in a number
  kWrongRun = 1,       // run id is not the receiver's current run
  kUnknownAgent = 2,   // agent id outside 0..agent_count-1
  kStaleStep = 3,      // step before the expected window
  kFutureStep = 4,     // step after the expected window
  kBadValue = 5,       // enum / status out of range, empty active set entry...
  kForeignWriter = 6,  // sent by a participant other than the one assigned (slot's agent, the world)
  kOversized = 7,      // a sequence longer than its bound (e.g. a tick's active set > agent count)
};
inline constexpr std::size_t kRejectKinds = 8;
const char* ToString(Reject r);

// Counts rejections per reason (single-threaded: the owner's main loop).
class RejectCounter {
 public:
  void Count(Reject r) { ++counts_[static_cast<std::size_t>(r)]; }
  // Counts a rejection of a sample sent by `source` (a participant prefix);
  // true the first time `source` is seen, so the caller logs once per source.
  bool Count(Reject r, const std::string& source) {
    Count(r);
    return sources_.insert(source).second;
  }
  // Distinct sources of the rejected samples counted with a source.
  std::size_t sources() const { return sources_.size(); }
  std::uint64_t count(Reject r) const { return counts_[static_cast<std::size_t>(r)]; }
  std::uint64_t total() const;
  // "wrong-run 3, stale-step 1" or "none".
  std::string Summary() const;
  void Reset() {
    counts_.fill(0);
    sources_.clear();
  }

 private:
  std::array<std::uint64_t, kRejectKinds> counts_{};
  std::set<std::string> sources_;
};

// The steps a receiver accepts: min_step..max_step inclusive.
struct StepWindow {
  std::uint64_t min_step = 0;
  std::uint64_t max_step = 0;
};

bool IsFinite(const wire::Vec3& v);

// The decision a state carries: finite commands, at most agent_count - 1
// obstacles, each another known agent, intervals without NaN and lo <= hi.
std::optional<Reject> CheckDecision(const wire::StepDecision& d, std::uint32_t agent_id, std::uint32_t agent_count);

// State samples of run `run_id` with `agent_count` agents.
std::optional<Reject> CheckState(const wire::State& s, std::uint64_t run_id, std::uint32_t agent_count,
                                 StepWindow window);
// Ticks of run `run_id` (active ids < agent_count, strictly increasing; a
// hub delivery snapshot, if any, lists exactly the active ids with finite positions).
std::optional<Reject> CheckTick(const wire::Tick& t, std::uint64_t run_id, std::uint32_t agent_count);
std::optional<Reject> CheckEvent(const wire::Event& e, std::uint64_t run_id, std::uint32_t agent_count);
std::optional<Reject> CheckOutcome(const wire::Outcome& o);

}  // namespace uavsim::dds
