#pragma once
// Strict command-line values (issue 15): one parser for the numeric options of every sub-command, so that
// `--steps 3x`, `--steps -5` or `--threads -1` are refused instead of being read as 3, ignored or replaced.
// The whole argument must be the number (io/detail/text_number.hpp: locale-independent, nothing after it)
// and lie in the option's range; the message names the option, the value given and the accepted range.
#include "apps/commands.hpp"

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace icetank::cli {

// A command line that cannot be acted on; main() prints "icetank COMMAND: <message>" and exits with 2.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// An option the command does not know; main() adds "did you mean" from the command's help text
// (apps/command_help.hpp) and exits with 2.
class UnknownOption : public UsageError {
 public:
  explicit UnknownOption(const std::string& option) : UsageError("unknown option '" + option + "'"), option_(option) {}
  const std::string& option() const { return option_; }

 private:
  std::string option_;
};

// The value after option args[i] (advancing i), or a UsageError "--out needs a value".
const std::string& optionValue(const Args& args, std::size_t& i);

// An integer in [lo, hi], e.g. integerOption("--steps", "3x", 1, kMaxSteps) throws
// "--steps '3x' is not an integer; expected an integer in [1, 1000000000]".
std::int64_t integerOption(const std::string& option, const std::string& text, std::int64_t lo, std::int64_t hi);

// An unsigned 64-bit integer (seeds): any value in [0, 2^64 - 1].
std::uint64_t unsignedOption(const std::string& option, const std::string& text);

// An output folder (`--out`): refused when io/output_directory.hpp refuses it (the filesystem root, a file).
const std::string& outputDirectoryOption(const std::string& option, const std::string& text);

// A finite number in [lo, hi], or in (lo, hi] when lo_open (for "> 0").
double numberOption(const std::string& option, const std::string& text, double lo,
                    double hi = std::numeric_limits<double>::infinity(), bool lo_open = false);

// A scenario override `--set PATH=VALUE` (io/scenario_reader.hpp ScenarioOverride): PATH and VALUE, or a
// UsageError "--set expects PATH=VALUE ...". Whether PATH names an element is the scenario reader's to say.
std::pair<std::string, std::string> overrideOption(const std::string& option, const std::string& text);

}  // namespace icetank::cli
