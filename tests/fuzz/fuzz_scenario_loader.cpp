// libFuzzer target: the scenario loader on arbitrary text (issue 7, part 6).
//
// Properties checked on every input (a violation aborts, which the fuzzer
// reports as a crash, like any sanitizer error):
//  - LoadScenarioText either returns or throws loader::ConfigError; every
//    line of the message starts with "fuzz.yaml:LINE:COLUMN: ";
//  - an accepted scenario passes core::ValidateScenario, its effective YAML
//    (ScenarioToYaml) loads again to the same YAML, and a few steps of the
//    in-process simulator run on it without a sanitizer error.
#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"

namespace {

void Require(bool ok, const char* what, const std::string& detail) {
  if (ok) return;
  std::fprintf(stderr, "fuzz_scenario_loader: %s\n%s\n", what, detail.c_str());
  std::abort();
}

bool StartsWithPlace(const std::string& line) {
  const std::string prefix = "fuzz.yaml:";
  if (line.compare(0, prefix.size(), prefix) != 0) return false;
  std::size_t i = prefix.size();
  for (int part = 0; part < 2; ++part) {
    const std::size_t start = i;
    while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
    if (i == start || i >= line.size() || line[i] != ':') return false;
    ++i;
  }
  return i < line.size() && line[i] == ' ';
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  uavsim::core::Scenario scenario;
  try {
    scenario = uavsim::loader::LoadScenarioText(text, "fuzz.yaml");
  } catch (const uavsim::loader::ConfigError& e) {
    const std::string what = e.what();
    std::size_t begin = 0;
    while (begin <= what.size()) {
      const std::size_t end = std::min(what.find('\n', begin), what.size());
      Require(StartsWithPlace(what.substr(begin, end - begin)), "error line without file:line:column", what);
      begin = end + 1;
    }
    return 0;
  }
  Require(uavsim::core::ValidateScenario(scenario).empty(), "accepted scenario fails validation", text);
  const std::string yaml = uavsim::loader::ScenarioToYaml(scenario);
  try {
    const uavsim::core::Scenario again = uavsim::loader::LoadScenarioText(yaml, "fuzz.yaml");
    Require(uavsim::loader::ScenarioToYaml(again) == yaml, "effective YAML does not round-trip", yaml);
  } catch (const uavsim::loader::ConfigError& e) {
    Require(false, "effective YAML of an accepted scenario is rejected", std::string(e.what()) + "\n" + yaml);
  }
  // A few steps of what `uavsim run --in-process` would do with it.
  if (scenario.agents.size() <= 8) {
    scenario.duration_s = std::min(scenario.duration_s, 8 * scenario.dt_s);
    uavsim::core::RunOptions options;
    options.keep_states = false;
    options.perturb = (size % 2) == 1;
    (void)uavsim::core::RunInProcess(scenario, scenario.default_seed, options, nullptr);
  }
  return 0;
}
