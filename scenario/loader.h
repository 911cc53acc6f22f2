#pragma once
// Loads a scenario file (plus --set overrides) into the typed schema, or throws ScenarioError.
#include <filesystem>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace testbed::scenario {

struct LoadedScenario {
  Scenario scenario;
  SourceMap sources;  // where each key came from, for later errors (file:line:col)
  std::filesystem::path file;
};

// overrides: "key.path=value" strings (value in YAML syntax: 0.5, true, [1, 2], text).
LoadedScenario load_scenario(const std::filesystem::path& file,
                             const std::vector<std::string>& overrides = {});

// Same, from text already in memory; `file_label` names it in errors.
LoadedScenario parse_scenario(const std::string& yaml_text, const std::string& file_label,
                              const std::vector<std::string>& overrides = {});

// Checks between fields (sizes that depend on each other, rates); throws ScenarioError.
void validate(const LoadedScenario& loaded);

}  // namespace testbed::scenario
