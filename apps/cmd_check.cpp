// icetank check SCENARIO.xml|NAME [--set PATH=VALUE ...]: reads and validates a scenario, sets the run up as
// `run` does (meshes, mass, ice field, every validation), short of stepping and writing output, and prints a
// one-paragraph summary, or the first error (exit 1).
#include "apps/cli_values.hpp"
#include "apps/commands.hpp"
#include "kernels/types/input_error.hpp"
#include "io/scenario_reader.hpp"
#include "kernels/runtime.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/scene/scene_builder.hpp"

#include <iostream>
#include <sstream>

namespace icetank::cli {

namespace {

void usage() {
  std::cerr << "usage: icetank check SCENARIO.xml|BUILTIN_NAME [--set PATH=VALUE ...]\n"
               "  reads the scenario, loads its meshes and floe file, and prints a summary\n"
               "  --set scene/ice/thickness_m=0.5   override an element (or PATH@attribute) before reading\n";
}

const char* typeName(SimulationType::Kind k) {
  switch (k) {
    case SimulationType::Kind::FreeRunning: return "free running";
    case SimulationType::Kind::Towing: return "towing";
    case SimulationType::Kind::Dp: return "dynamic positioning";
    case SimulationType::Kind::Moored: return "moored";
    case SimulationType::Kind::Fixed: return "fixed";
  }
  return "?";
}

const char* fieldName(IceFieldSpec::Kind k) {
  switch (k) {
    case IceFieldSpec::Kind::None: return "none";
    case IceFieldSpec::Kind::Level: return "level ice";
    case IceFieldSpec::Kind::Random: return "random floes";
    case IceFieldSpec::Kind::Grid: return "grid of floes";
    case IceFieldSpec::Kind::SizeDistributed: return "size-distributed floes";
    case IceFieldSpec::Kind::Dense: return "dense floes";
    case IceFieldSpec::Kind::File: return "floes from file";
  }
  return "?";
}

// The vessel as the set-up built it: a summary phrase.
std::string describeVessel(const Scenario& sc, const World& w, const SceneInfo& info) {
  const VesselSpec& v = sc.scene.vessel;
  if (!v.present || w.vessel < 0) return "none";
  const RigidBody& b = w.bodies[static_cast<std::size_t>(w.vessel)];
  std::ostringstream s;
  s.precision(6);
  if (!v.builtin_hull.empty())
    s << "built-in " << v.builtin_hull << " (" << b.collision_pieces.size() << " collision pieces, scale " << v.scale
      << ")";
  else
    s << v.fluid_mesh_path << " (" << (b.fluid_mesh ? b.fluid_mesh->triangles.size() : 0) << " triangles, volume "
      << b.fluid_mesh_volume_m3 << " m^3), " << b.collision_pieces.size() << " collision pieces from "
      << v.collision_mesh_path;
  s << ", mass " << info.vessel_mass_kg << " kg";
  return s.str();
}

std::string describeField(const Scenario& sc, const SceneInfo& info) {
  const IceFieldSpec& f = sc.scene.ice_field;
  std::ostringstream s;
  s.precision(6);
  s << fieldName(f.kind);
  if (f.kind == IceFieldSpec::Kind::File) s << " (" << f.floe_file_path << ")";
  else if (f.kind != IceFieldSpec::Kind::None)
    s << " in [" << f.x_min_m << ", " << f.x_max_m << "] x [" << f.y_min_m << ", " << f.y_max_m << "] m";
  if (!info.field_summary.empty()) s << ": " << info.field_summary;
  return s.str();
}

}  // namespace

int checkCommand(const Args& args) {
  std::string input;
  std::vector<ScenarioOverride> overrides;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--set") {
      overrides.push_back(overrideOption(args[i], optionValue(args, i)));
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw UnknownOption(args[i]);
    } else if (input.empty()) {
      input = args[i];
    } else {
      std::cerr << "icetank check: unexpected argument '" << args[i] << "'\n";
      usage();
      return 2;
    }
  }
  if (input.empty()) {
    usage();
    return 2;
  }
  try {
    const Scenario sc = loadScenario(input, overrides);
    // The set-up of a run, short of stepping: every check `run` makes before its first step is made here by
    // the same code (buildWorld: meshes, mass, ice field and its validation, floes against the vessel).
    Runtime runtime(sc.simulation.threads);   // the world's buffers are Kokkos views (destroyed first)
    SceneInfo info;
    const World world = buildWorld(sc, info);
    const SimulationSettings& sim = sc.simulation;
    std::ostringstream s;
    s.precision(6);
    s << "ok: " << sc.source_path << ": " << sim.steps << " steps, dt " << sim.time_step_s << " s ("
      << static_cast<double>(sim.steps) * sim.time_step_s << " s simulated)\n";
    s << "  vessel: " << describeVessel(sc, world, info) << "\n";
    s << "  type: " << typeName(sc.scene.type.kind);
    if (sc.scene.type.kind == SimulationType::Kind::Towing) s << " at " << sc.scene.type.towing.speed_mps << " m/s";
    if (sc.scene.type.kind == SimulationType::Kind::Moored) s << " on " << sc.scene.type.mooring.size() << " lines";
    s << "\n  tank: " << sc.scene.tank.length_m << " x " << sc.scene.tank.width_m << " x " << sc.scene.tank.depth_m
      << " m" << (sc.scene.tank.walls ? "" : " (no walls)") << "\n";
    s << "  field: " << describeField(sc, info) << "\n";
    s << "  output: " << sc.output.directory << "\n";
    std::cout << s.str();
    return 0;
  } catch (const InputError& e) {
    std::cerr << "icetank check: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace icetank::cli
