// icetank mesh hull TYPE [--name value ...] --out PREFIX: writes PREFIX_fluid.obj and PREFIX_collision.obj of a
// parametric hull (scenarios/scene/hulls.hpp) and prints its volumes and the collision pieces' excess volume.
#include "apps/cli_values.hpp"
#include "apps/commands.hpp"
#include "scenarios/scene/hulls.hpp"

#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace icetank::cli {

namespace {
void usage() {
  std::cerr << "usage: icetank mesh hull TYPE [--PARAM VALUE ...] --out PREFIX\n"
               "  box      --length_m --beam_m --draft_m --depth_m\n"
               "  ship     --length_m --beam_m --draft_m --depth_m [--stem_angle_deg 25] [--entrance_half_angle_deg 22.5]\n"
               "           [--stern_length_fraction 0.15] [--transom_beam_fraction 0.7] [--bow_pieces 4]\n"
               "  wigley   --length_m --beam_m --draft_m --depth_m [--n_x 40] [--n_z 10] [--pieces 10]\n"
               "  cylinder --radius_m --draft_m --depth_m [--segments 32]\n"
               "  cone     --waterline_radius_m --cone_angle_deg --draft_m --depth_m [--segments 32]\n"
               "writes PREFIX_fluid.obj and PREFIX_collision.obj (x forward, y to port, z up, z = 0 the waterline)\n";
}
}  // namespace

int meshHullCommand(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    usage();
    return args.empty() ? 2 : 0;
  }
  const std::string type = args[0];
  std::string prefix;
  std::vector<std::pair<std::string, double>> params;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0 || i + 1 >= args.size()) {
      std::cerr << "icetank mesh hull: expected '--PARAM VALUE', got '" << a << "'\n";
      usage();
      return 2;
    }
    const std::string name = a.substr(2), text = args[++i];
    if (name == "out") {
      prefix = text;
      continue;
    }
    // Any finite number here; makeHullByName checks each parameter's own range and names it.
    params.emplace_back(name, numberOption(a, text, -std::numeric_limits<double>::infinity()));
  }
  if (prefix.empty()) {
    std::cerr << "icetank mesh hull: --out PREFIX is required\n";
    usage();
    return 2;
  }
  const HullMeshes hull = makeHullByName(type, params, "command line");
  const std::string fluid_path = prefix + "_fluid.obj", collision_path = prefix + "_collision.obj";
  writeObj(fluid_path, hull.fluid);
  writeCollisionObj(collision_path, hull.collision);
  const double excess = hull.collision_volume_m3 - hull.fluid_volume_m3;
  std::printf("hull: %s\n", hull.description.c_str());
  std::printf("fluid mesh: %s (%zu vertices, %zu triangles)\n", fluid_path.c_str(), hull.fluid.vertices_m.size(),
              hull.fluid.triangles.size());
  std::printf("collision: %s (%zu convex pieces)\n", collision_path.c_str(), hull.collision.size());
  std::printf("fluid_volume_m3=%.6f displacement_m3=%.6f collision_volume_m3=%.6f difference_m3=%.6g difference_percent=%.4f\n",
              hull.fluid_volume_m3, hull.displacement_m3, hull.collision_volume_m3, excess,
              100.0 * excess / hull.fluid_volume_m3);
  return 0;
}

}  // namespace icetank::cli
