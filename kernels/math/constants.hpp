#pragma once
// Mathematical constants, once (M_PI is POSIX, not C++17).
namespace icetank {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace icetank
