// What the monitor knows about a run before and after it: the assignment
// (RunInfo) and the world's outcome with the monitor's own counts
// (RunSummary). Plain data, shared by the recorder and its observers.
#pragma once

#include <cstdint>
#include <string>

#include "core/run_tracker.hpp"

namespace uavsim::monitor {

struct RunInfo {
  std::uint64_t run_id = 0;
  std::string scenario;
  std::uint64_t seed = 0;
  std::uint32_t agents = 0;
  std::string scenario_yaml;  // effective configuration, as assigned
  bool perturb = false;       // initial states perturbed from the seed
};

struct RunSummary {
  core::Outcome outcome;
  double wall_time_s = 0.0;       // the world's wall time of the run
  std::uint32_t agents_lost = 0;  // agents the world declared lost
  std::string rejected_samples;   // the monitor's validation counters ("none" if clean)
};

}  // namespace uavsim::monitor
