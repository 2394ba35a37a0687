// The Monte-Carlo table (Table V quantities) as Markdown.
#pragma once

#include <string>
#include <vector>

#include "core/statistics.hpp"

namespace uavsim::cli {

struct TableRow {
  std::string scenario;
  std::string mode;
  std::uint32_t agents = 0;
  core::MonteCarloStats stats;
};

std::string FormatMarkdownTable(const std::vector<TableRow>& rows);

}  // namespace uavsim::cli
