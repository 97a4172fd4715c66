// icetank check SCENARIO.xml|NAME [--set PATH=VALUE ...]: reads and validates a scenario, loads and checks
// its meshes and floe file, and prints a one-paragraph summary, or the first error (exit 1).
#include "apps/commands.hpp"
#include "io/floe_file.hpp"
#include "io/input_error.hpp"
#include "io/obj_mesh.hpp"
#include "io/scenario_reader.hpp"
#include "kernels/mass_properties.hpp"
#include "scenarios/builtin.hpp"
#include "scenarios/hulls.hpp"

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

// The vessel's hull, loaded and checked as the run would: a summary phrase.
std::string checkVessel(const Scenario& sc) {
  const VesselSpec& v = sc.scene.vessel;
  if (!v.present) return "none";
  std::ostringstream s;
  s.precision(6);
  if (!v.builtin_hull.empty()) {
    const HullMeshes h = makeHullByName(v.builtin_hull, v.builtin_parameters, sc.source_path);
    s << "built-in " << v.builtin_hull << " (" << h.description << "; " << h.collision.size()
      << " collision pieces, scale " << v.scale << ")";
    return s.str();
  }
  const TriangleMesh fluid = loadFluidMesh(v.fluid_mesh_path, v.scale);
  const auto pieces = loadCollisionPieces(v.collision_mesh_path, v.scale);
  const MeshMassProperties m = computeMassProperties(fluid, 1.0);
  s << v.fluid_mesh_path << " (" << fluid.triangles.size() << " triangles, volume " << m.volume_m3 << " m^3), "
    << pieces.size() << " collision pieces from " << v.collision_mesh_path;
  if (v.mass_kg > 0) s << ", mass " << v.mass_kg << " kg";
  return s.str();
}

std::string checkField(const Scenario& sc) {
  const IceFieldSpec& f = sc.scene.ice_field;
  std::ostringstream s;
  s.precision(6);
  s << fieldName(f.kind);
  if (f.kind == IceFieldSpec::Kind::File) {
    FloeFileDefaults d;
    d.thickness_m = sc.scene.ice.thickness_m.value;
    d.density_kgpm3 = sc.scene.ice.density_kgpm3;
    d.sigma_f_Pa = sc.scene.ice.flexural_strength_Pa.value;
    d.sigma_c_Pa = sc.scene.ice.compressive_strength_Pa.value;
    d.water_density_kgpm3 = sc.scene.fluid.density_kgpm3;
    s << " (" << readFloeFile(f.floe_file_path, d).size() << " floes in " << f.floe_file_path << ")";
  } else if (f.kind != IceFieldSpec::Kind::None) {
    s << " in [" << f.x_min_m << ", " << f.x_max_m << "] x [" << f.y_min_m << ", " << f.y_max_m << "] m";
    if (f.kind != IceFieldSpec::Kind::Level) s << ", concentration " << f.concentration;
  }
  return s.str();
}

}  // namespace

int checkCommand(const Args& args) {
  std::string input;
  std::vector<ScenarioOverride> overrides;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      usage();
      return 0;
    }
    if (args[i] == "--set" && i + 1 < args.size()) {
      const std::string& kv = args[++i];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) {
        std::cerr << "icetank check: --set expects PATH=VALUE, got '" << kv << "'\n";
        return 2;
      }
      overrides.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else if (input.empty() && args[i].rfind("--", 0) != 0) {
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
    const BuiltinScenario* builtin = findBuiltinScenario(input);
    const Scenario sc = builtin ? readScenarioText(builtin->xml, "builtin:" + input, ".", overrides)
                                : readScenarioFile(input, overrides);
    const SimulationSettings& sim = sc.simulation;
    std::ostringstream s;
    s.precision(6);
    s << "ok: " << sc.source_path << ": " << sim.steps << " steps, dt " << sim.time_step_s << " s ("
      << static_cast<double>(sim.steps) * sim.time_step_s << " s simulated)\n";
    s << "  vessel: " << checkVessel(sc) << "\n";
    s << "  type: " << typeName(sc.scene.type.kind);
    if (sc.scene.type.kind == SimulationType::Kind::Towing) s << " at " << sc.scene.type.towing.speed_mps << " m/s";
    if (sc.scene.type.kind == SimulationType::Kind::Moored) s << " on " << sc.scene.type.mooring.size() << " lines";
    s << "\n  tank: " << sc.scene.tank.length_m << " x " << sc.scene.tank.width_m << " x " << sc.scene.tank.depth_m
      << " m" << (sc.scene.tank.walls ? "" : " (no walls)") << "\n";
    s << "  field: " << checkField(sc) << "\n";
    s << "  output: " << sc.output.directory << "\n";
    std::cout << s.str();
    return 0;
  } catch (const InputError& e) {
    std::cerr << "icetank check: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace icetank::cli
