#pragma once
// Sub-commands of the `icetank` command line, one file each (apps/cmd_<name>.cpp).
// Each takes the arguments after its name and returns the process exit code (0 ok, 1 failure, 2 usage);
// a UsageError (apps/cli_values.hpp) thrown by one is printed by main() and exits with 2.
#include <string>
#include <vector>

namespace icetank::cli {

using Args = std::vector<std::string>;

int runCommand(const Args& args);      // icetank run SCENARIO.xml|default [--threads N] [--out DIR] [--steps N]
int checkCommand(const Args& args);    // icetank check SCENARIO.xml
int infoCommand(const Args& args);     // icetank info
int meshCommand(const Args& args);     // icetank mesh inspect FILE.obj [--scale L] | icetank mesh hull ...
int meshHullCommand(const Args& args); // icetank mesh hull TYPE [--param value ...] --out PREFIX (called by meshCommand)
int fieldCommand(const Args& args);    // icetank field SCENARIO.xml --svg FIELD.svg [--floes FILE]
int renderCommand(const Args& args);   // icetank render RESULT.h5 --time T --png FILE.png [--every N]
int viewCommand(const Args& args);     // icetank view RESULT.h5 [--port P] [--max-seconds S]
int sweepCommand(const Args& args);    // icetank sweep SWEEP.xml --out DIR [--task N] [--jobs J]
int scaleCommand(const Args& args);    // icetank scale RESULT.h5 --to full|model --out OUT.h5


}  // namespace icetank::cli
