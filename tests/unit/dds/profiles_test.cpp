// dds/profiles: the XML profiles load, or fail loudly.
#include "dds/profiles.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "dds/dds_error.hpp"

namespace uavsim::dds {
namespace {

TEST(Profiles, MissingFileIsAnError) { EXPECT_THROW(LoadProfiles("/nonexistent/uavsim_profiles.xml"), ProfileError); }

TEST(Profiles, FileWithoutTheNamedProfilesIsAnError) {
  const std::string path = std::string(UAVSIM_TEST_OUT_DIR) + "/empty_profiles.xml";
  std::filesystem::create_directories(UAVSIM_TEST_OUT_DIR);
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<dds xmlns=\"http://www.eprosima.com/XMLSchemas/"
                         "fastRTPS_Profiles\"><profiles></profiles></dds>\n";
  EXPECT_THROW(LoadProfiles(path), ProfileError);
}

TEST(Profiles, TheShippedFileLoads) {
  EXPECT_NO_THROW(LoadProfiles(std::string(UAVSIM_SOURCE_DIR) + "/config/dds/uavsim_profiles.xml"));
}

}  // namespace
}  // namespace uavsim::dds
