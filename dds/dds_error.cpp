#include "dds/dds_error.hpp"

namespace uavsim::dds {

using eprosima::fastrtps::types::ReturnCode_t;

const char* ReturnCodeName(const ReturnCode_t& rc) {
  switch (rc()) {
    case ReturnCode_t::RETCODE_OK: return "RETCODE_OK";
    case ReturnCode_t::RETCODE_ERROR: return "RETCODE_ERROR";
    case ReturnCode_t::RETCODE_UNSUPPORTED: return "RETCODE_UNSUPPORTED";
    case ReturnCode_t::RETCODE_BAD_PARAMETER: return "RETCODE_BAD_PARAMETER";
    case ReturnCode_t::RETCODE_PRECONDITION_NOT_MET: return "RETCODE_PRECONDITION_NOT_MET";
    case ReturnCode_t::RETCODE_OUT_OF_RESOURCES: return "RETCODE_OUT_OF_RESOURCES";
    case ReturnCode_t::RETCODE_NOT_ENABLED: return "RETCODE_NOT_ENABLED";
    case ReturnCode_t::RETCODE_IMMUTABLE_POLICY: return "RETCODE_IMMUTABLE_POLICY";
    case ReturnCode_t::RETCODE_INCONSISTENT_POLICY: return "RETCODE_INCONSISTENT_POLICY";
    case ReturnCode_t::RETCODE_ALREADY_DELETED: return "RETCODE_ALREADY_DELETED";
    case ReturnCode_t::RETCODE_TIMEOUT: return "RETCODE_TIMEOUT";
    case ReturnCode_t::RETCODE_NO_DATA: return "RETCODE_NO_DATA";
    case ReturnCode_t::RETCODE_ILLEGAL_OPERATION: return "RETCODE_ILLEGAL_OPERATION";
    default: return "RETCODE_(unknown)";
  }
}

void CheckRc(const ReturnCode_t& rc, const std::string& what) {
  if (rc != ReturnCode_t::RETCODE_OK) throw DdsError(what + " failed: " + ReturnCodeName(rc));
}

}  // namespace uavsim::dds
