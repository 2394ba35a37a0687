// dds/node: the parts of the node base that need no participant: Seconds,
// the exit-code table, and RunNodeMain (argument errors, exceptions).
#include "dds/node.hpp"

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dds/dds_error.hpp"

namespace uavsim::dds {
namespace {

TEST(Node, SecondsIsASteadyClockDuration) {
  EXPECT_EQ(Seconds(1.5), std::chrono::milliseconds(1500));
  EXPECT_EQ(Seconds(0.0), std::chrono::steady_clock::duration::zero());
  EXPECT_EQ(Seconds(2e-9), std::chrono::nanoseconds(2));
}

TEST(Node, ExitCodesAreDistinct) {
  const std::set<int> codes{kExitOk,          kExitError,       kExitUsage,      kExitWorldLost,
                            kExitJoinTimeout, kExitStartFailed, kExitInterrupted};
  EXPECT_EQ(codes.size(), 7u);
  EXPECT_EQ(kExitOk, 0);
  EXPECT_EQ(kExitUsage, 2) << "CLI11 usage errors and bad configuration share 2";
}

int Main(std::vector<std::string> args, const std::function<int()>& body) {
  CLI::App app{"test"};
  int n = 0;
  app.add_option("--n", n)->check(CLI::PositiveNumber);
  std::vector<const char*> argv{"test"};
  for (const auto& a : args) argv.push_back(a.c_str());
  return RunNodeMain("test", app, static_cast<int>(argv.size()), const_cast<char**>(argv.data()), body);
}

TEST(Node, MainReturnsTheBodysCode) {
  bool ran = false;
  EXPECT_EQ(Main({"--n", "3"},
                 [&] {
                   ran = true;
                   return kExitWorldLost;
                 }),
            kExitWorldLost);
  EXPECT_TRUE(ran);
}

TEST(Node, MainArgumentErrorsExitUsageWithoutRunning) {
  bool ran = false;
  const auto body = [&] {
    ran = true;
    return kExitOk;
  };
  EXPECT_EQ(Main({"--n", "-1"}, body), kExitUsage);
  EXPECT_EQ(Main({"--bogus"}, body), kExitUsage);
  EXPECT_FALSE(ran);
  EXPECT_EQ(Main({"--help"}, body), kExitOk);
  EXPECT_FALSE(ran) << "--help prints and exits";
}

TEST(Node, MainMapsExceptionsToExitCodes) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(Main({}, []() -> int { throw ProfileError("bad profiles file x.xml"); }), kExitUsage);
  EXPECT_EQ(Main({}, []() -> int { throw std::runtime_error("boom"); }), kExitError);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("test: bad profiles file x.xml\n"), std::string::npos) << err;
  EXPECT_NE(err.find("test: boom\n"), std::string::npos) << err;
}

}  // namespace
}  // namespace uavsim::dds
