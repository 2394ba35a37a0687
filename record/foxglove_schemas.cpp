#include "record/foxglove_schemas.hpp"

// Foxglove picks its panels by schema name; the schema text documents the
// fields for the reader and for tools that validate JSON against it.
namespace uavsim::record::schemas {
namespace {
#define UAVSIM_VEC3 \
  R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}}})"
#define UAVSIM_QUAT                                                                                      \
  R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},)" \
  R"("w":{"type":"number"}}})"
#define UAVSIM_TIME R"({"type":"object","properties":{"sec":{"type":"integer"},"nsec":{"type":"integer"}}})"
#define UAVSIM_COLOR                                                                                     \
  R"({"type":"object","properties":{"r":{"type":"number"},"g":{"type":"number"},"b":{"type":"number"},)" \
  R"("a":{"type":"number"}}})"
#define UAVSIM_POSE R"({"type":"object","properties":{"position":)" UAVSIM_VEC3 R"(,"orientation":)" UAVSIM_QUAT "}}"
}  // namespace

const char* const kSceneUpdate =
    R"({"title":"foxglove.SceneUpdate","type":"object","properties":{)"
    R"("deletions":{"type":"array","items":{"type":"object","properties":{"timestamp":)" UAVSIM_TIME
    R"(,"type":{"type":"integer","description":"0 matching id, 1 all"},"id":{"type":"string"}}}},)"
    R"("entities":{"type":"array","items":{"type":"object","properties":{)"
    R"("timestamp":)" UAVSIM_TIME R"(,"frame_id":{"type":"string"},"id":{"type":"string"},)"
    R"("lifetime":)" UAVSIM_TIME R"(,"frame_locked":{"type":"boolean"},)"
    R"("metadata":{"type":"array","items":{"type":"object","properties":{"key":{"type":"string"},)"
    R"("value":{"type":"string"}}}},)"
    R"("spheres":{"type":"array","items":{"type":"object","properties":{"pose":)" UAVSIM_POSE R"(,"size":)" UAVSIM_VEC3
    R"(,"color":)" UAVSIM_COLOR R"(}}},)"
    R"("arrows":{"type":"array","items":{"type":"object","properties":{"pose":)" UAVSIM_POSE
    R"(,"shaft_length":{"type":"number"},"shaft_diameter":{"type":"number"},"head_length":{"type":"number"},)"
    R"("head_diameter":{"type":"number"},"color":)" UAVSIM_COLOR R"(}}},)"
    R"("cubes":{"type":"array","items":{"type":"object","properties":{"pose":)" UAVSIM_POSE R"(,"size":)" UAVSIM_VEC3
    R"(,"color":)" UAVSIM_COLOR R"(}}},)"
    R"("lines":{"type":"array","items":{"type":"object","properties":{)"
    R"("type":{"type":"integer","description":"0 line strip, 1 line loop, 2 line list"},"pose":)" UAVSIM_POSE
    R"(,"thickness":{"type":"number"},"scale_invariant":{"type":"boolean"},)"
    R"("points":{"type":"array","items":)" UAVSIM_VEC3 R"(},"color":)" UAVSIM_COLOR
    R"(,"colors":{"type":"array","items":)" UAVSIM_COLOR
    R"(},"indices":{"type":"array","items":{"type":"integer"}}}}},)"
    R"("texts":{"type":"array","items":{"type":"object","properties":{"pose":)" UAVSIM_POSE
    R"(,"billboard":{"type":"boolean"},"font_size":{"type":"number"},"scale_invariant":{"type":"boolean"},)"
    R"("color":)" UAVSIM_COLOR R"(,"text":{"type":"string"}}}})"
    R"(}}}}})";

const char* const kFrameTransforms =
    R"({"title":"foxglove.FrameTransforms","type":"object","properties":{"transforms":{"type":"array","items":)"
    R"({"type":"object","properties":{"timestamp":)" UAVSIM_TIME
    R"(,"parent_frame_id":{"type":"string"},"child_frame_id":{"type":"string"},)"
    R"("translation":)" UAVSIM_VEC3 R"(,"rotation":)" UAVSIM_QUAT R"(}}}}})";

const char* const kLog =
    R"({"title":"foxglove.Log","type":"object","properties":{"timestamp":)" UAVSIM_TIME
    R"(,"level":{"type":"integer","description":"1 debug, 2 info, 3 warning, 4 error, 5 fatal"},)"
    R"("message":{"type":"string"},"name":{"type":"string"},"file":{"type":"string"},"line":{"type":"integer"}}})";

const char* const kAgentStep =
    R"({"title":"uavsim.AgentStep","description":"One agent's state at a step and the decision of the step that led to it",)"
    R"("type":"object","properties":{"agent":{"type":"integer"},"name":{"type":"string"},)"
    R"("step":{"type":"integer"},"time_s":{"type":"number"},)"
    R"("position_enu_m":)" UAVSIM_VEC3 R"(,"velocity_enu_mps":)" UAVSIM_VEC3
    R"(,"speed_mps":{"type":"number"},"attitude_rad":{"type":"object","properties":{"roll":{"type":"number"},)"
    R"("pitch":{"type":"number"},"yaw":{"type":"number"}}},)"
    R"("status":{"type":"string","enum":["active","arrived","lost"]},"waypoint_index":{"type":"integer"},)"
    R"("compute_us":{"type":"number"},)"
    R"("decision":{"type":"object","properties":{"avoiding":{"type":"boolean"},)"
    R"("heading_error_rad":{"type":"number"},"elevation_error_rad":{"type":"number"},)"
    R"("accel_cmd_radps2":{"type":"object","properties":{"roll":{"type":"number"},"pitch":{"type":"number"},)"
    R"("yaw":{"type":"number"}}},"min_tau_lo_s":{"type":["number","null"]},"max_r_res_hi_m":{"type":["number","null"]},)"
    R"("obstacles":{"type":"array","items":{"type":"object","properties":{"obstacle":{"type":"integer"},)"
    R"("tracked":{"type":"boolean"},"threat":{"type":"boolean"},"conflict":{"type":"boolean"},)"
    R"("head_on":{"type":"boolean"},"used":{"type":"boolean"},)"
    R"("tau_lo_s":{"type":["number","null"]},"tau_hi_s":{"type":["number","null"]},)"
    R"("r_res_lo_m":{"type":["number","null"]},"r_res_hi_m":{"type":["number","null"]}}}}}}}})";

const char* const kFrame =
    R"({"title":"uavsim.Frame","description":"The whole swarm at one step, for the live page",)"
    R"("type":"object","properties":{"run":{"type":"string"},"scenario":{"type":"string"},)"
    R"("step":{"type":"integer"},"time_s":{"type":"number"},"dt_s":{"type":"number"},)"
    R"("agents":{"type":"array","items":{"type":"object","properties":{"id":{"type":"integer"},)"
    R"("name":{"type":"string"},"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},)"
    R"("radius_m":{"type":"number"},"status":{"type":"string"},"avoiding":{"type":"boolean"},)"
    R"("waypoint_index":{"type":"integer"},)"
    R"("waypoints_enu_m":{"type":"array","items":{"type":"array","items":{"type":"number"}}}}}}}})";

#undef UAVSIM_VEC3
#undef UAVSIM_QUAT
#undef UAVSIM_TIME
#undef UAVSIM_COLOR
#undef UAVSIM_POSE

}  // namespace uavsim::record::schemas
