// Strict YAML loading of scenarios into core::Scenario: the public face of
// loader/, the one configuration boundary (yaml-cpp stays private to it).
//
// Unknown keys, missing required keys, wrong types, non-finite numbers and
// out-of-range values are errors. Each error names the file, line, column
// and key path, e.g.
//   config/scenarios/s2.yaml:12:5: agents[1].radius_m: must be > 0 (got -2.5)
// The CLI prints ConfigError::what() and exits with code 2.
//
// loader/ by job: config_error (the message shape and the one escaping
// rule), config_text (reading a file, the text guard against yaml-cpp 0.7's
// loops), yaml_kit (the strict reading kit, internal), scenario_schema (the
// option key tables, internal), scenario_loader (this: the scenario schema),
// scenario_writer (the effective configuration as YAML), checks_loader (the
// checks schema of `uavsim check`).
#pragma once

#include <string>

#include "core/scenario.hpp"
#include "loader/config_error.hpp"
#include "loader/config_text.hpp"
#include "loader/scenario_writer.hpp"

namespace uavsim::loader {

// Loads and validates a scenario file. Throws ConfigError.
core::Scenario LoadScenarioFile(const std::string& path);
// Same, from text; `source_name` is used in messages in place of a path.
core::Scenario LoadScenarioText(const std::string& text, const std::string& source_name);

}  // namespace uavsim::loader
