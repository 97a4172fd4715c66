#pragma once
// Ready-made scenarios (scenarios/xml/*.xml), compiled into the binary so `icetank run default` works from
// any directory. Each XML documents its case at its top.
#include <string>
#include <vector>

namespace icetank {

struct BuiltinScenario {
  std::string name;   // "default", "dp_fullscale", ...
  std::string xml;    // the file's text
};

const std::vector<BuiltinScenario>& builtinScenarios();
// The scenario called `name`, or nullptr.
const BuiltinScenario* findBuiltinScenario(const std::string& name);

// A scenario file, or a built-in scenario by name (`icetank run default`). Throws InputError.
struct Scenario;
Scenario loadScenario(const std::string& file_or_name);

}  // namespace icetank
