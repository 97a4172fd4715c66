#pragma once
// The Python module `icetank` (docs/python.md): one registration function per concept, called by module.cpp.
#include <pybind11/pybind11.h>

namespace icetank::python {

// ScenarioError (file, element, message), DivergenceError, and the translation of the C++ exceptions.
void registerExceptions(pybind11::module_& m);
// Scenario: load_scenario(name or path, overrides), Scenario.from_xml, check().
void registerScenario(pybind11::module_& m);
// Simulation: step, run, state as numpy views, loads, thrust, Python controllers, checkpoints.
void registerSimulation(pybind11::module_& m);

// The parallel runtime (Kokkos + TBB) of the process: made at import, thread count changeable.
void ensureRuntime();

}  // namespace icetank::python
