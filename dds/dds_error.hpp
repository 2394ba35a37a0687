// The error type of the dds/ layer and the check every Fast DDS return code
// goes through. A failed call throws DdsError naming the call and the code;
// the processes catch it at main() and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>

#include <fastrtps/types/TypesBase.h>

namespace uavsim::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A missing or invalid QoS profile file: a configuration error (exit code 2).
class ProfileError : public DdsError {
 public:
  using DdsError::DdsError;
};

// Name of a Fast DDS return code ("RETCODE_TIMEOUT", ...).
const char* ReturnCodeName(const eprosima::fastrtps::types::ReturnCode_t& rc);

// Throws DdsError("`what` failed: RETCODE_...") unless rc is RETCODE_OK.
void CheckRc(const eprosima::fastrtps::types::ReturnCode_t& rc, const std::string& what);
// Some calls return bool; a bool must never pass for a return code (true == 1
// == RETCODE_ERROR).
void CheckRc(bool, const std::string&) = delete;

// Throws DdsError("`what` failed") if `p` is null (entity creation).
template <typename T>
T* CheckCreated(T* p, const std::string& what) {
  if (p == nullptr) throw DdsError(what + " failed (see the Fast DDS log above)");
  return p;
}

}  // namespace uavsim::dds
