// Strict YAML loading of scenarios into core::Scenario.
//
// Unknown keys, missing required keys, wrong types, non-finite numbers and
// out-of-range values are errors. Each error names the file, line, column
// and key path, e.g.
//   config/scenarios/s2.yaml:12:5: agents[1].radius_m: must be > 0, got -2.5
// The CLI prints ConfigError::what() and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>

#include "core/scenario.hpp"

namespace uavsim::loader {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole text of a configuration file. A file that cannot be opened or
// read throws ConfigError "path:1:1: (file): cannot open: reason" (or
// "cannot read"), so that every configuration error has the same shape; so
// does a file larger than 64 MiB (no scenario is that large).
std::string ReadConfigFile(const std::string& path);

// Throws ConfigError "source:line:column: (text): ..." unless `text` is UTF-8
// without control characters other than tab, line feed and carriage return
// (as YAML requires). Run before the YAML parser: yaml-cpp 0.7 can exhaust
// memory on some malformed byte sequences (found by fuzzing).
void CheckConfigText(const std::string& text, const std::string& source_name);

// How many YAML documents `text` holds: 0, 1 or 2 (two or more), and where
// the second starts (1-based). Reads at most two documents: yaml-cpp 0.7's
// LoadAll can loop without end, allocating, on a stray token (a ',' where a
// node starts, found by fuzzing), so the loaders never call it. Throws
// ConfigError "source:line:column: (yaml): syntax error: ..." on bad YAML.
struct YamlDocuments {
  int count = 0;
  int second_line = 0;
  int second_column = 0;
};
YamlDocuments CountYamlDocuments(const std::string& text, const std::string& source_name);

// Loads and validates a scenario file. Throws ConfigError.
core::Scenario LoadScenarioFile(const std::string& path);
// Same, from text; `source_name` is used in messages in place of a path.
core::Scenario LoadScenarioText(const std::string& text, const std::string& source_name);

// The effective configuration of a scenario as YAML text (all keys, defaults
// filled in), which LoadScenarioText accepts again and which is recorded in
// the run record.
std::string ScenarioToYaml(const core::Scenario& scenario);

}  // namespace uavsim::loader
