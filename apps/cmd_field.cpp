// icetank field: generates the ice field of a scenario alone (no simulation), prints what the paper reports
// for it (achieved concentration, floe count, generation time; Metrikin Sec. 4.3.2), draws an SVG top view
// (like Fig. 15) and optionally writes the floes as a floe file (io/floe_file.hpp) for editing and re-use.
#include "apps/cli_values.hpp"
#include "apps/commands.hpp"
#include "io/floe_file.hpp"
#include "kernels/types/input_error.hpp"
#include "kernels/types/scenario.hpp"
#include "kernels/runtime.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/icefield/ice_field.hpp"

#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

namespace icetank::cli {

namespace {
void usage() {
  std::cerr << "usage: icetank field SCENARIO.xml|NAME [--svg FIELD.svg] [--floes FLOES.txt] [--threads N] "
               "[--seed S]\n"
               "  generates the scenario's <ice_field>, prints its statistics, and writes an SVG top view\n"
               "  and/or a floe file (readable by <ice_field kind=\"file\">)\n";
}
}  // namespace

int fieldCommand(const Args& args) {
  std::string scenario_arg, svg_path, floes_path;
  std::optional<int> threads;   // not given: the scenario's <threads>
  bool seed_given = false;
  std::uint64_t seed = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--svg") svg_path = optionValue(args, i);
    else if (a == "--floes") floes_path = optionValue(args, i);
    else if (a == "--threads") threads = static_cast<int>(integerOption(a, optionValue(args, i), 0, kMaxThreads));
    else if (a == "--seed") seed = unsignedOption(a, optionValue(args, i)), seed_given = true;
    else if (!a.empty() && a[0] == '-') throw UnknownOption(a);
    else if (scenario_arg.empty()) {
      scenario_arg = a;
    } else {
      std::cerr << "icetank field: more than one scenario given ('" << scenario_arg << "', '" << a << "')\n";
      return 2;
    }
  }
  if (scenario_arg.empty()) {
    usage();
    return 2;
  }
  try {
    const Scenario scenario = loadScenario(scenario_arg);
    Runtime runtime(threads ? *threads : scenario.simulation.threads);   // 0: all hardware threads
    IceFieldSpec spec = scenario.scene.ice_field;
    if (seed_given) spec.seed = seed;
    const IceFieldResult field =
        generateIceField(spec, scenario.scene.ice, scenario.scene.fluid, scenario.scene.tank, scenario.source_path);
    std::cout << "icetank field: " << scenario_arg << ", kind " << iceFieldKindName(spec.kind) << ", seed " << spec.seed
              << ", " << runtime.threads() << " thread(s)\n"
              << formatIceFieldStats(field.stats);
    if (!svg_path.empty()) {
      writeIceFieldSvg(svg_path, field, spec, scenario.scene.tank);
      std::cout << "wrote " << svg_path << "\n";
    }
    if (!floes_path.empty()) {
      writeFloeFile(floes_path, field.floes);
      std::cout << "wrote " << floes_path << " (" << field.floes.size() << " floes)\n";
    }
  } catch (const InputError& e) {
    std::cerr << "icetank field: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace icetank::cli
