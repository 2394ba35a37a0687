// dds/node_options: the shared options parse and forward.
#include "dds/node_options.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

namespace uavsim::dds {
namespace {

TEST(NodeOptions, LossPercentParsedAndForwarded) {
  NodeOptions options;
  CLI::App app;
  AddSharedNodeOptions(app, options);
  app.parse(std::vector<std::string>{"7", "--loss-percent"});  // CLI11 parses a reversed vector
  EXPECT_EQ(options.loss_percent, 7);
  EXPECT_EQ(ForwardedNodeArgs(options), (std::vector<std::string>{"--loss-percent", "7"}));
  NodeOptions none;
  EXPECT_TRUE(ForwardedNodeArgs(none).empty()) << "no loss: nothing forwarded";
  CLI::App bad;
  NodeOptions o2;
  AddSharedNodeOptions(bad, o2);
  EXPECT_THROW(bad.parse(std::vector<std::string>{"101", "--loss-percent"}), CLI::ParseError);
}

}  // namespace
}  // namespace uavsim::dds
