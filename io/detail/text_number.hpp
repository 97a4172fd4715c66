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
// allowed). This is the one number parser of every reader (scenario XML, OBJ meshes, floe files, sweeps).
// Rejected: NaN and infinity (no physical input needs them and they poison the solver); hexadecimal
// ("0x10"); a cut exponent ("1e"); trailing text ("5abc", "1,9"); a magnitude beyond double ("1e999"); and
// a non-zero literal that underflows to zero or to a subnormal ("1e-999", "4.9e-324"): its value would be
// silently wrong or without precision, and no physical quantity lies below 2.2e-308 in SI units.
bool parseFiniteDouble(std::string_view text, double& value);

// A decimal integer filling the whole text (blanks around it and a leading '+' allowed).
bool parseInt64(std::string_view text, std::int64_t& value);

// A non-negative decimal integer filling the whole text.
bool parseUint64(std::string_view text, std::uint64_t& value);

}  // namespace icetank::detail
