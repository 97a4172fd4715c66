// Scenarios from Python: built-in names, files or XML text, with overrides given as a dict of element paths
// (the paths of sweeps: "scene/ice/thickness_m", "scene/fluid/current_mps@x"); check() sets the run up as
// `icetank check` does. Errors are icetank.ScenarioError with the file, the element path and the message.
#include "apps/python/py_bindings.hpp"

#include "kernels/types/input_error.hpp"
#include "io/scenario_reader.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/scene/scene_builder.hpp"
#include "scenarios/step/simulation.hpp"

#include <pybind11/stl.h>

#include <filesystem>
#include <string>
#include <vector>

namespace py = pybind11;

namespace icetank::python {

namespace {

py::object g_scenario_error;
py::object g_divergence_error;

// Override values may be given as numbers or text; XML wants text. Numbers go through repr, so a float
// round-trips exactly.
std::vector<ScenarioOverride> overridesFrom(const py::dict& d) {
  std::vector<ScenarioOverride> out;
  for (const auto& kv : d) {
    const std::string path = py::str(kv.first);
    const py::handle v = kv.second;
    std::string text;
    if (py::isinstance<py::bool_>(v)) text = v.cast<bool>() ? "true" : "false";
    else if (py::isinstance<py::str>(v)) text = v.cast<std::string>();
    else text = py::repr(v).cast<std::string>();
    out.emplace_back(path, text);
  }
  return out;
}

Scenario loadScenarioWith(const std::string& name_or_path, const py::dict& overrides) {
  return loadScenario(name_or_path, overridesFrom(overrides));
}

const char* kindName(SimulationType::Kind k) {
  switch (k) {
    case SimulationType::Kind::FreeRunning: return "free_running";
    case SimulationType::Kind::Towing: return "towing";
    case SimulationType::Kind::Dp: return "dp";
    case SimulationType::Kind::Moored: return "moored";
    case SimulationType::Kind::Fixed: return "fixed";
  }
  return "?";
}

}  // namespace

void registerExceptions(py::module_& m) {
  // Plain Python classes (so that they can carry attributes), created once.
  g_scenario_error = py::module_::import("builtins").attr("type")(
      "ScenarioError", py::make_tuple(py::handle(PyExc_ValueError)),
      py::dict(py::arg("__doc__") = "A scenario, mesh, floe or checkpoint file that icetank refuses. Attributes: "
                                    "file, element (XML path, line, ...), message.",
               py::arg("__module__") = "icetank"));
  g_divergence_error = py::module_::import("builtins").attr("type")(
      "DivergenceError", py::make_tuple(py::handle(PyExc_RuntimeError)),
      py::dict(py::arg("__doc__") = "The simulation blew up (NaN, energy runaway); the output written so far stays "
                                    "readable.",
               py::arg("__module__") = "icetank"));
  m.attr("ScenarioError") = g_scenario_error;
  m.attr("DivergenceError") = g_divergence_error;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = g_scenario_error(e.what());
      err.attr("file") = e.file();
      err.attr("element") = e.element();
      err.attr("message") = std::string(e.what());
      PyErr_SetObject(g_scenario_error.ptr(), err.ptr());
    } catch (const SimulationDiverged& e) {
      PyErr_SetString(g_divergence_error.ptr(), e.what());
    }
  });
}

void registerScenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", "A scenario as read from XML (docs/scenario.md); pass it to Simulation.")
      .def_static("from_xml",
                  [](const std::string& xml, const std::string& base_dir, const std::string& name,
                     const py::dict& overrides) {
                    return readScenarioText(xml, name, base_dir, overridesFrom(overrides));
                  },
                  py::arg("xml"), py::arg("base_dir") = ".", py::arg("name") = "<python>",
                  py::arg("overrides") = py::dict(),
                  "Reads scenario XML text; relative mesh and floe paths resolve against base_dir.")
      .def_property_readonly("source", [](const Scenario& s) { return s.source_path; })
      .def_property_readonly("xml", [](const Scenario& s) { return s.source_text; },
                             "The XML that runs, overrides included.")
      .def_property_readonly("time_step_s", [](const Scenario& s) { return s.simulation.time_step_s; })
      .def_property_readonly("steps", [](const Scenario& s) { return s.simulation.steps; })
      .def_property_readonly("seed", [](const Scenario& s) { return s.simulation.seed; })
      .def_property_readonly("kind", [](const Scenario& s) { return std::string(kindName(s.scene.type.kind)); },
                             "free_running, towing, dp, moored or fixed.")
      .def("check",
           [](const Scenario& s) {
             // What `icetank check` does: the whole set-up of a run (meshes, mass, field and its validation).
             ensureRuntime();
             SceneInfo info;
             const World world = buildWorld(s, info);
             py::dict d;
             d["floes"] = world.floes.size();
             d["vessel_mass_kg"] = info.vessel_mass_kg;
             d["vessel_displacement_m3"] = info.vessel_displacement_m3;
             d["field"] = info.field_summary;
             return d;
           },
           "Sets the run up short of stepping, raising ScenarioError for anything `icetank run` refuses; "
           "returns a summary dict (floes, vessel_mass_kg, vessel_displacement_m3, field).")
      .def("__repr__", [](const Scenario& s) {
        return "<icetank.Scenario " + s.source_path + ": " + kindName(s.scene.type.kind) + ", " +
               std::to_string(s.simulation.steps) + " steps of " + std::to_string(s.simulation.time_step_s) + " s>";
      });
  m.def("load_scenario", &loadScenarioWith, py::arg("name_or_path"), py::arg("overrides") = py::dict(),
        "A built-in scenario by name (default, dp_fullscale, moored_cone, level_icebreaker, field_100k) or a "
        "scenario file, with overrides {element path: value} applied before it is read.");
  m.def("builtin_scenarios", [] {
    std::vector<std::string> names;
    for (const auto& b : builtinScenarios()) names.push_back(b.name);
    return names;
  });
}

}  // namespace icetank::python
