#pragma once
// Options of a scenario-suite run that writes no files: `steps` steps, the rest at their defaults.
#include "scenarios/step/simulation.hpp"

#include <cstdint>

namespace icetank::test {

inline SimulationOptions noOutput(std::int64_t steps) {
  SimulationOptions o;
  o.write_output = false;
  o.steps = steps;
  return o;
}

}  // namespace icetank::test
