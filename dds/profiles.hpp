// QoS profiles from XML (config/dds/uavsim_profiles.xml). Fast DDS only logs
// XML errors and falls back to defaults, so LoadProfiles checks by itself that
// the file exists and that every profile uavsim uses was actually loaded;
// anything else is a DdsError before any participant is created.
#pragma once

#include <string>
#include <vector>

namespace uavsim::dds {

inline constexpr const char* kParticipantProfile = "uavsim.participant";

// Topic names (all under "uavsim/") and the short names used in profiles.
inline constexpr const char* kJoinTopic = "join";
inline constexpr const char* kAssignTopic = "assign";
inline constexpr const char* kTickTopic = "tick";
inline constexpr const char* kStateTopic = "state";
inline constexpr const char* kEventTopic = "event";
inline constexpr const char* kOutcomeTopic = "outcome";
inline constexpr const char* kStepsTopic = "steps";
const std::vector<std::string>& AllTopics();

std::string TopicName(const std::string& topic);      // "uavsim/state"
std::string WriterProfile(const std::string& topic);  // "uavsim.state.writer"
std::string ReaderProfile(const std::string& topic);  // "uavsim.state.reader"

// The profiles file to use: `cli_path` if not empty, else the environment
// variable FASTRTPS_DEFAULT_PROFILES_FILE, else the file installed beside the
// executable (../share/uavsim/dds/uavsim_profiles.xml), else the source tree's.
std::string ResolveProfilesPath(const std::string& cli_path);

// Loads `path` as the default profiles file (sets FASTRTPS_DEFAULT_PROFILES_FILE
// and calls load_profiles()), then verifies the participant profile and the
// writer/reader profiles of every topic. Throws DdsError naming the file and
// the first missing profile.
void LoadProfiles(const std::string& path);

}  // namespace uavsim::dds
