// `icetank`: the command line. Dispatches to one sub-command per file (see commands.hpp); the help texts and
// the "did you mean" suggestions come from apps/command_help.hpp.
//
// Habits a user brings from other tools (issue 17, item 6): `icetank help [CMD]`, `icetank CMD --help` and
// `icetank --version` print on stdout and exit 0; a usage error prints on stderr and exits 2, with a
// suggestion when the command or option looks like a typo.
#include "apps/cli_values.hpp"
#include "apps/command_help.hpp"
#include "apps/commands.hpp"
#include "icetank_build_info.hpp"

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>

namespace {

using icetank::cli::Args;

struct Command {
  const char* name;
  int (*fn)(const Args&);
};

const Command kCommands[] = {
    {"run", icetank::cli::runCommand},       {"check", icetank::cli::checkCommand},
    {"info", icetank::cli::infoCommand},     {"mesh", icetank::cli::meshCommand},
    {"field", icetank::cli::fieldCommand},   {"render", icetank::cli::renderCommand},
    {"view", icetank::cli::viewCommand},     {"sweep", icetank::cli::sweepCommand},
    {"scale", icetank::cli::scaleCommand},
};

std::vector<std::string> commandNames() {
  std::vector<std::string> names;
  for (const auto& h : icetank::cli::commandHelps()) names.emplace_back(h.name);
  return names;
}

int unknownCommand(const std::string& word) {
  std::cerr << "icetank: unknown command '" << word << "'";
  if (const std::string near = icetank::cli::closestMatch(word, commandNames()); !near.empty())
    std::cerr << "; did you mean '" << near << "'?";
  std::cerr << "\n" << icetank::cli::overallHelp();
  return 2;
}

// `icetank help [CMD]`
int help(const Args& args) {
  if (args.empty()) {
    std::cout << icetank::cli::overallHelp();
    return 0;
  }
  const std::string& topic = args[0] == "--help" || args[0] == "-h" ? std::string("help") : args[0];
  if (const auto* h = icetank::cli::findCommandHelp(topic)) {
    std::cout << h->text;
    return 0;
  }
  return unknownCommand(args[0]);
}

bool asksForHelp(const Args& args) {
  return std::any_of(args.begin(), args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << icetank::cli::overallHelp();
    return 2;
  }
  const std::string first = argv[1];
  const Args args(argv + 2, argv + argc);
  if (first == "--help" || first == "-h" || first == "help") return help(args);
  if (first == "--version" || first == "-V" || first == "version") {
    std::cout << "icetank " << ICETANK_VERSION << " (" << ICETANK_BUILD_TYPE << ")\n";
    return 0;
  }
  for (const auto& c : kCommands) {
    if (first != c.name) continue;
    const auto* text = icetank::cli::findCommandHelp(c.name);
    if (asksForHelp(args)) {
      std::cout << text->text;
      return 0;
    }
    try {
      return c.fn(args);
    } catch (const icetank::cli::UnknownOption& e) {
      std::cerr << "icetank " << c.name << ": " << e.what();
      const std::string near = icetank::cli::closestMatch(e.option(), icetank::cli::optionsInHelp(text->text));
      if (!near.empty()) std::cerr << "; did you mean '" << near << "'?";
      std::cerr << "\n(icetank help " << c.name << " lists its options)\n";
      return 2;
    } catch (const icetank::cli::UsageError& e) {
      std::cerr << "icetank " << c.name << ": " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "icetank " << c.name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  return unknownCommand(first);
}
