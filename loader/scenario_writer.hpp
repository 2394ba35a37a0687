// The effective configuration of a scenario as YAML text: every key, with
// defaults and the preset filled in, numbers in their shortest exact form,
// strings double-quoted and escaped by loader/'s one rule. LoadScenarioText
// reads it back to an equal scenario; it is what the run record keeps.
#pragma once

#include <string>

#include "core/scenario.hpp"

namespace uavsim::loader {

std::string ScenarioToYaml(const core::Scenario& scenario);

}  // namespace uavsim::loader
