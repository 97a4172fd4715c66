// Strict command-line values (apps/cli_values.hpp).
#include "apps/cli_values.hpp"

#include "io/detail/text_number.hpp"
#include "kernels/types/input_error.hpp"
#include "io/output_directory.hpp"

#include <cmath>

namespace icetank::cli {

namespace {

// The argument as the message quotes it: printable characters only, at most 40 of them.
std::string quoted(const std::string& text) {
  std::string s;
  for (char c : text.substr(0, 40)) s += (c >= 32 && c < 127) ? c : '?';
  return "'" + s + (text.size() > 40 ? "...'" : "'");
}

// Digits with an optional sign: a whole number, just too large for 64 bits when parsing failed.
bool looksWhole(const std::string& text) {
  const std::string_view s = detail::trimBlanks(text);
  const std::size_t first = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
  return s.size() > first && s.find_first_not_of("0123456789", first) == std::string_view::npos;
}

[[noreturn]] void refuse(const std::string& option, const std::string& text, const std::string& problem,
                         const std::string& expected) {
  throw UsageError(option + " " + quoted(text) + " " + problem + "; expected " + expected);
}

}  // namespace

const std::string& optionValue(const Args& args, std::size_t& i) {
  if (i + 1 >= args.size()) throw UsageError(args[i] + " needs a value");
  return args[++i];
}

std::int64_t integerOption(const std::string& option, const std::string& text, std::int64_t lo, std::int64_t hi) {
  const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  std::int64_t v = 0;
  if (!detail::parseInt64(text, v)) refuse(option, text, looksWhole(text) ? "is out of range" : "is not an integer", expected);
  if (v < lo || v > hi) refuse(option, text, "is out of range", expected);
  return v;
}

std::uint64_t unsignedOption(const std::string& option, const std::string& text) {
  std::uint64_t v = 0;
  if (!detail::parseUint64(text, v))
    refuse(option, text, looksWhole(text) ? "is out of range" : "is not an integer",
           "an integer in [0, 18446744073709551615]");
  return v;
}

const std::string& outputDirectoryOption(const std::string& option, const std::string& text) {
  if (const std::string problem = outputDirectoryProblem(text); !problem.empty()) throw UsageError(option + " " + problem);
  return text;
}

std::pair<std::string, std::string> overrideOption(const std::string& option, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError(option + " expects PATH=VALUE (e.g. scene/ice/thickness_m=0.5), got '" + text + "'");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

double numberOption(const std::string& option, const std::string& text, double lo, double hi, bool lo_open) {
  std::string expected = "a finite number";
  if (std::isfinite(lo) && std::isfinite(hi))
    expected += std::string(" in ") + (lo_open ? "(" : "[") + messageNumber(lo) + ", " + messageNumber(hi) + "]";
  else if (std::isfinite(lo))
    expected += (lo_open ? " > " : " >= ") + messageNumber(lo);
  else if (std::isfinite(hi))
    expected += " <= " + messageNumber(hi);
  double v = 0;
  if (!detail::parseFiniteDouble(text, v)) refuse(option, text, "is not a finite number", expected);
  if ((lo_open ? !(v > lo) : !(v >= lo)) || !(v <= hi)) refuse(option, text, "is out of range", expected);
  return v;
}

}  // namespace icetank::cli
