#include "dds/node_options.hpp"

#include <filesystem>

namespace uavsim::dds {

void AddSharedNodeOptions(CLI::App& app, NodeOptions& options) {
  app.add_option("--profiles", options.profiles,
                 "Fast DDS XML profiles (default: FASTRTPS_DEFAULT_PROFILES_FILE, else the installed or "
                 "source config/dds/uavsim_profiles.xml)")
      ->check(CLI::ExistingFile);
  app.add_option("--secure", options.secure_dir,
                 "DDS-Security on: the directory made by scripts/make-security.sh (CAs, governance, "
                 "one sub-directory per identity)")
      ->check(CLI::ExistingDirectory);
}

std::vector<std::string> ForwardedNodeArgs(const NodeOptions& options) {
  std::vector<std::string> args;
  if (!options.profiles.empty()) {
    args.push_back("--profiles");
    args.push_back(options.profiles);
  }
  if (!options.secure_dir.empty()) {
    // Absolute: a child may resolve it from another directory.
    args.push_back("--secure");
    args.push_back(std::filesystem::absolute(options.secure_dir).string());
  }
  return args;
}

}  // namespace uavsim::dds
