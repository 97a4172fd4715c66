#pragma once
// Scenario XML in (Metrikin Sec. 3.1): <scenario> with <simulation>, <scene> and <output>; every element
// is documented in docs/scenario.md with unit, default and range. Whatever is wrong — an unknown element or
// attribute (a typo), a value that is not a number, out of range or of the wrong kind, a missing required
// value, a combination that cannot run — is an InputError naming the file, the element path (like
// /scenario/scene/ice/thickness_m) and what is expected.
#include "kernels/types/scenario.hpp"

#include <string>
#include <utility>
#include <vector>

namespace icetank {

// One change applied to the XML before it is read (used by `icetank sweep` and `--set`): the element path
// below <scenario> ("scene/ice/thickness_m"), or an attribute of it after '@' ("scene/fluid/current_mps@x"),
// and the new text. Missing elements on the path are created, so a sweep may set what the base file leaves
// at its default; the path itself must name documented elements, or the override is an InputError.
using ScenarioOverride = std::pair<std::string, std::string>;

// Reads a scenario file; mesh and floe-file paths in it are resolved relative to the file's directory.
Scenario readScenarioFile(const std::string& path, const std::vector<ScenarioOverride>& overrides = {});

// Reads scenario XML held in memory. `source_name` names it in messages and becomes Scenario::source_path;
// relative paths are resolved against `base_dir`.
Scenario readScenarioText(const std::string& xml, const std::string& source_name, const std::string& base_dir,
                          const std::vector<ScenarioOverride>& overrides = {});

// Checks the cross-field rules that make a scenario runnable (towing needs a speed > 0, DP a gain, the ice
// field inside the tank, ...). readScenario* call it; programs that build a Scenario in code may too.
// Throws InputError naming `source_name` and the element path of the offending value.
void validateScenario(const Scenario& scenario, const std::string& source_name);

}  // namespace icetank
