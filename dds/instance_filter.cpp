#include "dds/instance_filter.hpp"

#include <cstdint>
#include <cstring>

namespace uavsim::dds {

using eprosima::fastrtps::types::ReturnCode_t;

bool InstanceFilter::evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const GUID_t&) const {
  // Encapsulation header (4 bytes: 0x00 0x00 big endian CDR, 0x00 0x01 little
  // endian), then the string: a uint32 length counting the terminating NUL,
  // the characters, the NUL.
  constexpr std::uint32_t kHeader = 4;
  if (payload.data == nullptr || payload.length < kHeader + 4) return false;
  const unsigned char* d = payload.data;
  if (d[0] != 0x00 || d[1] > 0x01) return false;  // not plain CDR
  const unsigned char* l = d + kHeader;
  const std::uint32_t len =
      d[1] == 0x01
          ? (std::uint32_t{l[0]} | std::uint32_t{l[1]} << 8 | std::uint32_t{l[2]} << 16 | std::uint32_t{l[3]} << 24)
          : (std::uint32_t{l[3]} | std::uint32_t{l[2]} << 8 | std::uint32_t{l[1]} << 16 | std::uint32_t{l[0]} << 24);
  if (len != instance_id_.size() + 1 || payload.length - (kHeader + 4) < len) return false;
  const char* chars = reinterpret_cast<const char*>(l + 4);
  return chars[instance_id_.size()] == '\0' && std::memcmp(chars, instance_id_.data(), instance_id_.size()) == 0;
}

InstanceFilterFactory& InstanceFilterFactory::Get() {
  static InstanceFilterFactory factory;
  return factory;
}

ReturnCode_t InstanceFilterFactory::create_content_filter(const char* filter_class_name, const char*,
                                                          const eprosima::fastdds::dds::TopicDataType*,
                                                          const char* filter_expression,
                                                          const ParameterSeq& filter_parameters,
                                                          eprosima::fastdds::dds::IContentFilter*& filter_instance) {
  if (filter_class_name == nullptr || std::strcmp(filter_class_name, kInstanceFilterClass) != 0) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  // A null expression updates the parameters of an existing instance.
  if (filter_expression != nullptr && std::strcmp(filter_expression, kInstanceFilterExpression) != 0) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  if (filter_expression == nullptr && filter_instance == nullptr) return ReturnCode_t::RETCODE_BAD_PARAMETER;
  if (filter_parameters.length() != 1 || filter_parameters[0] == nullptr) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  std::string id = filter_parameters[0];
  if (id.size() >= 2 && id.front() == '\'' && id.back() == '\'') id = id.substr(1, id.size() - 2);
  auto* filter = new InstanceFilter(std::move(id));
  delete static_cast<InstanceFilter*>(filter_instance);
  filter_instance = filter;
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t InstanceFilterFactory::delete_content_filter(const char* filter_class_name,
                                                          eprosima::fastdds::dds::IContentFilter* filter_instance) {
  if (filter_class_name == nullptr || std::strcmp(filter_class_name, kInstanceFilterClass) != 0) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  delete static_cast<InstanceFilter*>(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

}  // namespace uavsim::dds
