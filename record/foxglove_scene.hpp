// FoxgloveScene: turns a run's steps into Foxglove messages (JSON with
// jsonschema schemas), the one place that builds them for both the MCAP
// export (`uavsim export --mcap`) and the live server (`--live PORT`).
//
// Channels (Channels(), fixed for a run):
//   /scene/uavs     foxglove.SceneUpdate  each UAV a sphere of its radius,
//                   coloured by status (active blue, avoiding orange, arrived
//                   green, lost grey), its name, and its trail
//   /scene/markers  foxglove.SceneUpdate  way-points (green once reached) and
//                   collision markers, cumulative: the last message holds all
//   /tf             foxglove.FrameTransforms  world -> uav_<id>
//   /events         foxglove.Log          every event of the run
//   /uavsim/frame   uavsim.Frame          the swarm at a step (the live page)
//   /agent/<id>     uavsim.AgentStep      one agent's state and decision
//                   (tau, r_res per obstacle, commands): for the Plot panel
// Times: log time = simulated time (step * dt_s) in nanoseconds; message
// timestamps are simulated time too. Frame "world" is ENU, metres.
//
// Input: the run's scenario (radii, names, way-points, dt_s), then its steps
// in increasing order (any may be skipped: the live view decimates). Bad
// input: a step whose states do not match the scenario's agents throws
// std::invalid_argument naming the step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/agent_controller.hpp"
#include "core/run_tracker.hpp"
#include "core/scenario.hpp"
#include "core/state.hpp"

namespace uavsim::record {

struct SceneChannel {
  std::string topic;
  std::string schema_name;
  std::string schema_json;  // jsonschema
};

struct SceneMessage {
  std::size_t channel = 0;  // index into Channels()
  std::uint64_t log_time_ns = 0;
  std::string json;
};

// One step of a run as the scene needs it.
struct SceneStep {
  std::uint64_t step = 0;
  std::vector<core::AgentState> states;   // every agent, id order
  std::vector<core::Decision> decisions;  // per agent, or empty if not known
  std::vector<double> compute_us;         // per agent, or empty (0: not measured)
  std::vector<core::Event> events;        // events of the segment step -> step+1
};

class FoxgloveScene {
 public:
  // `label` names the run in the frames (e.g. "run 3"); `trail_points` is
  // how many past positions each trail keeps (at least 2).
  FoxgloveScene(core::Scenario scenario, std::string label, std::size_t trail_points = 160);

  const std::vector<SceneChannel>& Channels() const { return channels_; }
  // The messages of one step (markers only when they changed or at the
  // first step).
  std::vector<SceneMessage> Step(const SceneStep& step);

  static std::uint64_t Nanoseconds(double time_s);

 private:
  std::string UavScene(const SceneStep& s, std::uint64_t t_ns) const;
  std::string Markers(std::uint64_t t_ns) const;
  std::string Transforms(const SceneStep& s, std::uint64_t t_ns) const;
  std::string Frame(const SceneStep& s) const;
  std::string Agent(const SceneStep& s, std::size_t i) const;
  std::string EventLog(const core::Event& e) const;

  core::Scenario scenario_;
  std::string label_;
  std::size_t trail_points_;
  std::vector<SceneChannel> channels_;
  std::vector<std::deque<Eigen::Vector3d>> trails_;
  std::vector<std::uint32_t> waypoint_index_;  // per agent, last seen
  std::vector<bool> arrived_;
  struct Collision {
    Eigen::Vector3d where;
    double time_s;
    std::uint32_t a, b;
  };
  std::vector<Collision> collisions_;
  bool markers_sent_ = false;
};

}  // namespace uavsim::record
