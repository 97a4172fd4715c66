// `icetank`: the command line. Dispatches to one sub-command per file (see commands.hpp).
#include "apps/cli_values.hpp"
#include "apps/commands.hpp"

#include <cstring>
#include <exception>
#include <iostream>

namespace {

struct Command {
  const char* name;
  int (*fn)(const icetank::cli::Args&);
  const char* help;
};

const Command kCommands[] = {
    {"run", icetank::cli::runCommand, "run SCENARIO.xml|default [--threads N] [--out DIR] [--steps N]"},
    {"check", icetank::cli::checkCommand, "check SCENARIO.xml            validate a scenario without running it"},
    {"info", icetank::cli::infoCommand, "info                          version, build type, execution space, threads"},
    {"mesh", icetank::cli::meshCommand, "mesh inspect FILE.obj [--scale L] | mesh hull TYPE [params] --out PREFIX"},
    {"field", icetank::cli::fieldCommand, "field SCENARIO.xml --svg FIELD.svg [--floes FLOES.txt]"},
    {"render", icetank::cli::renderCommand, "render RESULT.h5 --time T --png FILE.png [--every N]"},
    {"view", icetank::cli::viewCommand, "view RESULT.h5 [--port P]     browser playback on localhost"},
    {"sweep", icetank::cli::sweepCommand, "sweep SWEEP.xml --out DIR [--task N] [--jobs J]"},
};

void usage() {
  std::cerr << "usage: icetank COMMAND [ARGS]\n\ncommands:\n";
  for (const auto& c : kCommands) std::cerr << "  " << c.help << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage();
    return argc < 2 ? 2 : 0;
  }
  icetank::cli::Args args(argv + 2, argv + argc);
  for (const auto& c : kCommands) {
    if (std::strcmp(argv[1], c.name) == 0) {
      try {
        return c.fn(args);
      } catch (const icetank::cli::UsageError& e) {
        std::cerr << "icetank " << c.name << ": " << e.what() << "\n";
        return 2;
      } catch (const std::exception& e) {
        std::cerr << "icetank " << c.name << ": error: " << e.what() << "\n";
        return 1;
      }
    }
  }
  std::cerr << "icetank: unknown command '" << argv[1] << "'\n";
  usage();
  return 2;
}
