#include "dds/guid.hpp"

#include <cstdio>

namespace uavsim::dds {

std::string PrefixText(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  std::string out;
  out.reserve(2 * eprosima::fastrtps::rtps::GuidPrefix_t::size);
  char buf[3];
  for (std::size_t i = 0; i < eprosima::fastrtps::rtps::GuidPrefix_t::size; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", static_cast<unsigned>(prefix.value[i]));
    out += buf;
  }
  return out;
}

std::string PrefixOf(const eprosima::fastrtps::rtps::InstanceHandle_t& handle) {
  return PrefixText(eprosima::fastrtps::rtps::iHandle2GUID(handle).guidPrefix);
}

}  // namespace uavsim::dds
