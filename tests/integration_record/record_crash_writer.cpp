// Test helper of record_crash_safety_test: writes a synthetic two-agent run
// into a record slowly, and after every commit prints "committed STEP"
// (flushed), until it is killed or has written MAX_STEPS steps.
// Usage: record_crash_writer RECORD COMMIT_EVERY_STEPS STEP_MS MAX_STEPS
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>

#include "record/record_writer.hpp"
#include "tests/unit/record/record_test_util.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s RECORD COMMIT_EVERY_STEPS STEP_MS MAX_STEPS\n", argv[0]);
    return 2;
  }
  using namespace uavsim;
  record::WriterOptions o;
  o.commit_every_steps = static_cast<std::uint32_t>(std::strtoul(argv[2], nullptr, 10));
  const int step_ms = std::atoi(argv[3]);
  const std::uint64_t max_steps = std::strtoull(argv[4], nullptr, 10);
  record::RecordWriter w(argv[1], o);
  const std::int64_t id = w.BeginRun(record::testing::TwoAgents(), record::RunInfo{});
  std::printf("run %lld\n", static_cast<long long>(id));
  std::fflush(stdout);
  std::optional<std::uint64_t> shown;
  for (std::uint64_t k = 0; k < max_steps; ++k) {
    w.AddStep(id, record::testing::SyntheticStep(k));
    if (w.LastCommittedStep(id) != shown) {
      shown = w.LastCommittedStep(id);
      std::printf("committed %llu\n", static_cast<unsigned long long>(*shown));
      std::fflush(stdout);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(step_ms));
  }
  return 0;
}
