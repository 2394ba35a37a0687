// cli/shm_cleanup: the /dev/shm cleaner removes only what it can attribute
// to the run's domain or to its child processes.
#include "cli/shm_cleanup.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace uavsim {
namespace {

TEST(ShmCleaner, RemovesOnlyWhatIsAttributable) {
  namespace fs = std::filesystem;
  const std::string dir = std::string(UAVSIM_TEST_OUT_DIR) + "/fake_shm";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto touch = [&](const std::string& n) { std::ofstream(dir + "/" + n) << "x"; };
  touch("fastrtps_port7400");                                             // domain 0: not ours, and old
  const cli::ShmCleaner cleaner(1, dir);                                  // domain 1: ports 7650..7899
  touch("fastrtps_port7660");                                             // ours
  touch("sem.fastrtps_port7661_mutex");                                   // ours
  touch("fastrtps_port7410");                                             // another domain's
  touch("fast_datasharing_01.0f.78.fd.39.30.aa.bb.00.00.00.00_0.0.3.3");  // pid 0x3039 = 12345
  touch("fast_datasharing_01.0f.78.fd.3a.30.aa.bb.00.00.00.00_0.0.3.3");  // pid 12346: not a child
  touch("fastrtps_0123456789abcdef");                                     // unlocked segment
  touch("fastrtps_0123456789abcdef_el");
  const auto removed = cleaner.Clean({12345});
  EXPECT_EQ(removed.size(), 5u);
  EXPECT_TRUE(fs::exists(dir + "/fastrtps_port7400"));
  EXPECT_TRUE(fs::exists(dir + "/fastrtps_port7410"));
  EXPECT_TRUE(fs::exists(dir + "/fast_datasharing_01.0f.78.fd.3a.30.aa.bb.00.00.00.00_0.0.3.3"));
  EXPECT_FALSE(fs::exists(dir + "/fastrtps_port7660"));
  EXPECT_FALSE(fs::exists(dir + "/fastrtps_0123456789abcdef"));
}

}  // namespace
}  // namespace uavsim
