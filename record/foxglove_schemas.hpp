// JSON Schemas (jsonschema encoding) of the messages FoxgloveScene writes:
// Foxglove's well-known schemas by their exact names (foxglove.SceneUpdate,
// foxglove.FrameTransforms, foxglove.Log), written from Foxglove's published
// message reference for the fields uavsim uses, and uavsim's own
// uavsim.AgentStep and uavsim.Frame. Each is a complete JSON document.
#pragma once

namespace uavsim::record::schemas {

extern const char* const kSceneUpdate;
extern const char* const kFrameTransforms;
extern const char* const kLog;
extern const char* const kAgentStep;
extern const char* const kFrame;

}  // namespace uavsim::record::schemas
