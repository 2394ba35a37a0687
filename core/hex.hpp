// The one text form of 64-bit identifiers and hashes (run ids, state
// hashes): 16 lower-case hex digits, zero-padded ("00000000000000ff").
// Used by the processes' logs and stdout, the run record and the commands.
#pragma once

#include <cstdint>
#include <string>

namespace uavsim::core {

std::string Hex16(std::uint64_t value);

}  // namespace uavsim::core
