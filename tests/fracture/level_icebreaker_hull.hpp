#pragma once
// The Lindqvist description of the built-in level_icebreaker hull (scenarios/xml/level_icebreaker.xml,
// docs/validation.md): L = 100, B = 20, T = 7 m, stem angle 25 deg, waterline entrance half-angle 30 deg.
// One copy for the formula test and the towing test.
#include "fracture/level_ice_resistance.hpp"

#include <cmath>

namespace icetank::test {

inline LindqvistHull levelIcebreakerHull() {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  LindqvistHull h;
  h.length_m = 100;
  h.beam_m = 20;
  h.draft_m = 7;
  h.stem_angle_rad = 25 * kDeg;
  h.entrance_half_angle_rad = 30 * kDeg;
  return h;
}

}  // namespace icetank::test
