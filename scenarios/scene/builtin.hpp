#pragma once
// Ready-made scenarios (scenarios/xml/*.xml), compiled into the binary so `icetank run default` works from
// any directory. Each XML documents its case at its top.
#include <string>
#include <utility>
#include <vector>

namespace icetank {

struct BuiltinScenario {
  std::string name;   // "default", "dp_fullscale", ...
  std::string xml;    // the file's text
};

const std::vector<BuiltinScenario>& builtinScenarios();
// The scenario called `name`, or nullptr.
const BuiltinScenario* findBuiltinScenario(const std::string& name);

// A scenario file, or a built-in scenario by name (`icetank run default`), with element values replaced by
// `overrides` (element path relative to <scenario>, value; as in a sweep, io/scenario_reader.hpp), which then
// are part of the scenario's XML. Throws InputError.
struct Scenario;
using ScenarioOverride = std::pair<std::string, std::string>;
Scenario loadScenario(const std::string& file_or_name, const std::vector<ScenarioOverride>& overrides = {});

}  // namespace icetank
