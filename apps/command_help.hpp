#pragma once
// The help texts of the `icetank` sub-commands, in one place (issue 17, item 6): `icetank help [CMD]` and
// `icetank CMD --help` print them on stdout, and "did you mean" suggestions for a mistyped command or option
// are drawn from them, so an option that is documented here is also one that can be suggested.
#include <string>
#include <vector>

namespace icetank::cli {

struct CommandHelp {
  const char* name;      // "run"
  const char* summary;   // one line for the command list
  const char* text;      // the full help: usage line(s), then one line per option
};

// Every sub-command, in the order `icetank help` lists them.
const std::vector<CommandHelp>& commandHelps();

// The help of command `name`, or nullptr.
const CommandHelp* findCommandHelp(const std::string& name);

// `icetank help`: the usage line and the list of commands with their summaries.
std::string overallHelp();

// The option names ("--threads", "-h", ...) that a help text mentions, each once, in order of appearance.
std::vector<std::string> optionsInHelp(const std::string& text);

// Edit distance of Damerau (optimal string alignment): insertions, deletions, substitutions and
// transpositions of neighbours each cost 1, so "rnu" is 1 from "run" and "--thread" 1 from "--threads".
std::size_t editDistance(const std::string& a, const std::string& b);

// The candidate closest to `word` when it is near enough to be a typo of it (distance at most a third of
// the word's length, at least 1, at most 3), else "". Ties go to the earlier candidate.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace icetank::cli
