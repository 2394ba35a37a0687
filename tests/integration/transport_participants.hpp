// Set-up of the tests that put two participants in one process and want
// their samples to go over the transport, as between processes: the uavsim
// profiles loaded, Fast DDS's intra-process delivery off (it would bypass
// every transport), and the node options of `domain` with warnings only.
#pragma once

#include <string>

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "dds/node_options.hpp"
#include "dds/profiles.hpp"

namespace uavsim::dds {

inline NodeOptions OverTheTransport(int domain) {
  LoadProfiles(std::string(UAVSIM_SOURCE_DIR) + "/config/dds/uavsim_profiles.xml");
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  NodeOptions options;
  options.domain_id = domain;
  options.log_level = "warn";
  return options;
}

}  // namespace uavsim::dds
