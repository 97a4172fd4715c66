#pragma once
// Locale-independent number parsing for the text inputs (scenario XML, floe files, command lines).
// std::from_chars is used instead of strtod/stream extraction because it ignores the C locale (a German
// locale would otherwise read "0,5") and reports exactly how much of the text it consumed.
#include <cstdint>
#include <string_view>

namespace icetank::detail {

// Surrounding blanks (space, tab, CR, LF) removed.
std::string_view trimBlanks(std::string_view s);

// A finite decimal or exponent number filling the whole text (blanks around it allowed, a leading '+'
// allowed). NaN and infinity are rejected: no physical input needs them and they poison the solver.
bool parseFiniteDouble(std::string_view text, double& value);

// A decimal integer filling the whole text (blanks around it and a leading '+' allowed).
bool parseInt64(std::string_view text, std::int64_t& value);

// A non-negative decimal integer filling the whole text.
bool parseUint64(std::string_view text, std::uint64_t& value);

}  // namespace icetank::detail
