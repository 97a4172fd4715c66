#pragma once
// The three sections of a scenario file (Metrikin Sec. 3.1), read element by element (internal to
// io/scenario_reader.cpp). Each function reads what its section documents in docs/scenario.md, checks each
// value's own range, and leaves cross-field rules to validateScenario.
#include "io/detail/xml_element.hpp"
#include "kernels/types/scenario.hpp"

#include <string>

namespace icetank::detail {

void readSimulationSection(XmlElement& e, SimulationSettings& s);
void readSceneSection(XmlElement& e, SceneSettings& s, const std::string& base_dir);
void readOutputSection(XmlElement& e, OutputSettings& s);

// A per-floe quantity: a plain number (constant) or <name dist="normal" mean=".." std=".." min=".." max=".."/>.
// `range` applies to the constant, mean or median and to the bounds.
bool readDistribution(XmlElement& parent, const char* name, Distribution& d, Range range);

// `path` relative to `base_dir` unless absolute; "" stays "".
std::string resolvePath(const std::string& base_dir, const std::string& path);

}  // namespace icetank::detail
