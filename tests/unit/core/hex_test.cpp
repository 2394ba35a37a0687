// core/hex: the one 16-hex-digit text of run ids and state hashes.
#include "core/hex.hpp"

#include <gtest/gtest.h>

namespace uavsim::core {
namespace {

TEST(Hex16, ZeroPaddedLowerCaseSixteenDigits) {
  EXPECT_EQ(Hex16(0), "0000000000000000");
  EXPECT_EQ(Hex16(0xabc), "0000000000000abc");
  EXPECT_EQ(Hex16(0x0123456789abcdefULL), "0123456789abcdef");
  EXPECT_EQ(Hex16(~0ULL), "ffffffffffffffff");
}

}  // namespace
}  // namespace uavsim::core
