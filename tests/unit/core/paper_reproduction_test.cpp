// The reproduction reading of docs/PAPER.md, run in-process: 100 perturbed
// runs (seeds 1..100) of S1, S2 and S3 with the interval-paper preset and the
// study's choices for what the paper leaves open. It asserts the study's
// table rows exactly, so any change of the paper path's results fails here
// (then re-run scripts/paper_study.py and update docs/PAPER.md and this
// file together).
#include <gtest/gtest.h>

#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"

namespace uavsim::core {
namespace {

struct Reading {
  const char* name;
  double range_sigma_m;
  VelocityEstimatorMode estimator;
  ThreatTrigger trigger;
  double perturb_position_sigma_m;
  double perturb_velocity_sigma_mps;
  double process_position_sigma_m;
  double process_attitude_sigma_rad;
};

struct Row {
  const char* file;
  std::uint32_t collided_runs;
  std::uint32_t waypoints_reached;
  std::uint32_t waypoints_total;
};

struct Counts {
  std::uint32_t collided = 0, reached = 0, total = 0;
};

Counts RunStudy(const Reading& reading, const char* file) {
  Scenario s = loader::LoadScenarioFile(std::string(UAVSIM_SOURCE_DIR) + "/config/scenarios/" + file);
  s.algorithm = *PresetConfig("interval-paper");
  s.algorithm.sensor.range_sigma_m = reading.range_sigma_m;
  s.algorithm.estimator.mode = reading.estimator;
  s.algorithm.avoidance.trigger = reading.trigger;
  s.algorithm.process_noise.position_sigma_m = reading.process_position_sigma_m;
  s.algorithm.process_noise.attitude_sigma_rad = reading.process_attitude_sigma_rad;
  s.perturbation.position_sigma_m = reading.perturb_position_sigma_m;
  s.perturbation.velocity_sigma_mps = reading.perturb_velocity_sigma_mps;
  Counts c;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    RunOptions o;
    o.keep_states = false;
    o.perturb = reading.perturb_position_sigma_m > 0.0 || reading.perturb_velocity_sigma_mps > 0.0;
    const Outcome out = RunInProcess(s, seed, o).outcome;
    c.collided += out.Collided() ? 1 : 0;
    c.reached += out.waypoints_reached;
    c.total += out.waypoints_total;
  }
  return c;
}

void ExpectRows(const Reading& reading, const std::vector<Row>& rows) {
  for (const Row& row : rows) {
    const Counts c = RunStudy(reading, row.file);
    EXPECT_EQ(c.collided, row.collided_runs) << reading.name << " " << row.file;
    EXPECT_EQ(c.reached, row.waypoints_reached) << reading.name << " " << row.file;
    EXPECT_EQ(c.total, row.waypoints_total) << reading.name << " " << row.file;
  }
}

// The preset's reading with range sigma `range_sigma_m`: the two-sample
// interval difference, sup tau, ALGORITHM.md's 1 m / 1 m/s perturbation, no
// process noise.
Reading PresetWithRangeSigma(const char* name, double range_sigma_m) {
  return {name, range_sigma_m, VelocityEstimatorMode::kPaperDifference, ThreatTrigger::kSup, 1.0, 1.0, 0.0, 0.0};
}

// The preset as it stands: Table II's width (range sigma 0.5 m).
TEST(PaperReproduction, PresetReading) {
  const Reading r = PresetWithRangeSigma("table-II / sup / 1m-1mps / off", 0.5);
  ExpectRows(r, {{"s1_intersection.yaml", 44, 200, 200},
                 {"s2_head_on.yaml", 22, 200, 200},
                 {"s3_concentric.yaml", 57, 300, 300}});
}

// OpenMAS's range sigma 0.1 m, otherwise as the preset.
TEST(PaperReproduction, OpenMasRangeSigmaReading) {
  const Reading r = PresetWithRangeSigma("openmas-0.1 / sup / 1m-1mps / off", 0.1);
  ExpectRows(
      r,
      {{"s1_intersection.yaml", 10, 200, 200}, {"s2_head_on.yaml", 1, 200, 200}, {"s3_concentric.yaml", 2, 300, 300}});
}

// The study's closest reading to Table V (docs/PAPER.md): every collision
// count inside the paper's Wilson interval, no way-point count.
TEST(PaperReproduction, ClosestReading) {
  const Reading r{"midpoint / sup / 5m-2mps / w-0.1m-0.005rad",
                  0.5,
                  VelocityEstimatorMode::kMidpointDifference,
                  ThreatTrigger::kSup,
                  5.0,
                  2.0,
                  0.1,
                  0.005};
  ExpectRows(
      r,
      {{"s1_intersection.yaml", 8, 200, 200}, {"s2_head_on.yaml", 4, 200, 200}, {"s3_concentric.yaml", 10, 300, 300}});
}

}  // namespace
}  // namespace uavsim::core
