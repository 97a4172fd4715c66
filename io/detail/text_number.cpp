#include "io/detail/text_number.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace icetank::detail {

std::string_view trimBlanks(std::string_view s) {
  const char* blanks = " \t\r\n";
  const auto first = s.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(blanks);
  return s.substr(first, last - first + 1);
}

namespace {
// from_chars rejects a leading '+'; people write "+1e-3" by hand, so accept one (but not "+-1").
std::string_view stripPlus(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') return s.substr(1);
  return s;
}
}  // namespace

bool parseFiniteDouble(std::string_view text, double& value) {
  std::string_view s = stripPlus(trimBlanks(text));
  if (s.empty()) return false;
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return false;
  // from_chars reports out of range only for a result of exactly 0; a subnormal result is an underflow too.
  if (v != 0 && std::fpclassify(v) == FP_SUBNORMAL) return false;
  value = v;
  return true;
}

bool parseInt64(std::string_view text, std::int64_t& value) {
  std::string_view s = stripPlus(trimBlanks(text));
  if (s.empty()) return false;
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return false;
  value = v;
  return true;
}

bool parseUint64(std::string_view text, std::uint64_t& value) {
  std::string_view s = stripPlus(trimBlanks(text));
  if (s.empty() || s[0] == '-') return false;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return false;
  value = v;
  return true;
}

}  // namespace icetank::detail
