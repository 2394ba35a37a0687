#include "dds/profiles.hpp"

#include <cstdlib>
#include <filesystem>
#include <set>

#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "dds/dds_error.hpp"

namespace uavsim::dds {

namespace fs = std::filesystem;
using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;

const std::vector<std::string>& AllTopics() {
  static const std::vector<std::string> kAll{kJoinTopic,  kAssignTopic,  kTickTopic, kStateTopic,
                                             kEventTopic, kOutcomeTopic, kStepsTopic};
  return kAll;
}

std::string TopicName(const std::string& topic) { return "uavsim/" + topic; }
std::string WriterProfile(const std::string& topic) { return "uavsim." + topic + ".writer"; }
std::string ReaderProfile(const std::string& topic) { return "uavsim." + topic + ".reader"; }

std::string ResolveProfilesPath(const std::string& cli_path) {
  if (!cli_path.empty()) return cli_path;
  if (const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path() / "../share/uavsim/dds/uavsim_profiles.xml";
    if (fs::exists(installed)) return fs::weakly_canonical(installed).string();
  }
  return UAVSIM_SOURCE_PROFILES;  // compile definition: the source tree's file
}

void LoadProfiles(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw ProfileError("DDS profiles file not found: " + path);
  }
  auto* factory = DomainParticipantFactory::get_instance();
  // load_profiles() reads the default file once per process; a later call
  // with another file (tests) loads that file explicitly.
  static std::set<std::string> loaded;
  static bool default_loaded = false;
  if (loaded.count(path) == 0) {
    if (!default_loaded) {
      // Only this variable is honoured by Fast DDS 2.9 (not FASTDDS_...).
      if (::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", path.c_str(), 1) != 0) {
        throw DdsError("setenv FASTRTPS_DEFAULT_PROFILES_FILE failed");
      }
      CheckRc(factory->load_profiles(), "load_profiles(" + path + ")");
      default_loaded = true;
    } else {
      CheckRc(factory->load_XML_profiles_file(path), "load_XML_profiles_file(" + path + ")");
    }
    loaded.insert(path);
  }

  eprosima::fastdds::dds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(kParticipantProfile, pqos) != ReturnCode_t::RETCODE_OK) {
    throw ProfileError(path + ": participant profile '" + kParticipantProfile +
                       "' not loaded (missing, or the XML is invalid: see the Fast DDS log)");
  }
  // Endpoint profiles are only reachable through a participant's publisher;
  // the XML manager answers the same question without creating one.
  using eprosima::fastrtps::xmlparser::XMLP_ret;
  using eprosima::fastrtps::xmlparser::XMLProfileManager;
  for (const auto& t : AllTopics()) {
    eprosima::fastrtps::PublisherAttributes pa;
    if (XMLProfileManager::fillPublisherAttributes(WriterProfile(t), pa, false) != XMLP_ret::XML_OK) {
      throw ProfileError(path + ": data_writer profile '" + WriterProfile(t) + "' not loaded");
    }
    eprosima::fastrtps::SubscriberAttributes sa;
    if (XMLProfileManager::fillSubscriberAttributes(ReaderProfile(t), sa, false) != XMLP_ret::XML_OK) {
      throw ProfileError(path + ": data_reader profile '" + ReaderProfile(t) + "' not loaded");
    }
  }
}

}  // namespace uavsim::dds
