#include "dds/node_options.hpp"

namespace uavsim::dds {

void AddSharedNodeOptions(CLI::App& app, NodeOptions& options) {
  app.add_option("--profiles", options.profiles,
                 "Fast DDS XML profiles (default: FASTRTPS_DEFAULT_PROFILES_FILE, else the installed or "
                 "source config/dds/uavsim_profiles.xml)")
      ->check(CLI::ExistingFile);
}

std::vector<std::string> ForwardedNodeArgs(const NodeOptions& options) {
  std::vector<std::string> args;
  if (!options.profiles.empty()) {
    args.push_back("--profiles");
    args.push_back(options.profiles);
  }
  return args;
}

}  // namespace uavsim::dds
