// icetank mesh inspect FILE.obj [--scale L]: prints what the OBJ file holds as a fluid mesh and as collision
// pieces (counts, closedness, volume, centre of volume, principal inertia per unit density, every defect);
// exit 1 when it cannot serve as a fluid mesh. `icetank mesh hull ...` is apps/cmd_mesh_hull.cpp.
#include "apps/cli_values.hpp"
#include "apps/commands.hpp"
#include "io/obj_mesh.hpp"

#include <iostream>
#include <limits>

namespace icetank::cli {

namespace {
void usage() {
  std::cerr << "usage: icetank mesh inspect FILE.obj [--scale L]\n"
               "       icetank mesh hull TYPE [--PARAM VALUE ...] --out PREFIX\n";
}

int inspect(const Args& args) {
  std::string path;
  double scale = 1.0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--scale") {
      scale = numberOption("--scale", optionValue(args, i), 0, std::numeric_limits<double>::infinity(), true);
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw UnknownOption(args[i]);
    } else if (path.empty()) {
      path = args[i];
    } else {
      std::cerr << "icetank mesh inspect: unexpected argument '" << args[i] << "'\n";
      usage();
      return 2;
    }
  }
  if (path.empty()) {
    usage();
    return 2;
  }
  const MeshReport report = inspectMesh(path, scale);
  std::cout << formatMeshReport(report);
  return report.readable && report.defects.empty() ? 0 : 1;
}
}  // namespace

int meshCommand(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    usage();
    return args.empty() ? 2 : 0;
  }
  const Args rest(args.begin() + 1, args.end());
  if (args[0] == "inspect") return inspect(rest);
  if (args[0] == "hull") return meshHullCommand(rest);
  std::cerr << "icetank mesh: unknown action '" << args[0] << "'\n";
  usage();
  return 2;
}

}  // namespace icetank::cli
