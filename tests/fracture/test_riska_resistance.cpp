// Riska et al. (1997) level-ice resistance (fracture/riska_resistance.hpp, shared/PHYSICS.md §4).
#include <catch2/catch.hpp>

#include "fracture/riska_resistance.hpp"

#include <cmath>

using namespace icetank;

TEST_CASE("Riska's resistance reproduces the PHYSICS.md test value", "[fracture][riska]") {
  // Oracle: PHYSICS.md §4, L 100, B 20, T 7, L_par 40, L_bow 25, phi1 30 deg, h 1 m: C1 553.80 kN,
  // C2 181.39 kN/(m/s), R(2 m/s) 916.57 kN; more digits from a separate Python evaluation of the formula.
  RiskaHull hull;   // the defaults are the test hull
  const RiskaResistance r = riskaResistance(hull, 1.0, 2.0);
  CHECK(r.c1_N == Approx(553795.7941176471).epsilon(1e-13));
  CHECK(r.c2_Nspm == Approx(181387.0).epsilon(1e-13));
  CHECK(r.total_N == Approx(916569.7941176471).epsilon(1e-13));
  CHECK(std::abs(r.c1_N - 553.80e3) < 0.01e3);
  CHECK(std::abs(r.total_N - 916.57e3) < 0.01e3);
}

TEST_CASE("Riska's speed term is in the same unit as its constant term (the bracket bug)", "[fracture][riska]") {
  // The circulating snippet C1 + (C2 v) * 1000 adds kN to N; the formula is (C1 + C2 v) kN.
  const RiskaHull hull;
  const double r0 = riskaResistance(hull, 1.0, 0.0).total_N, r3 = riskaResistance(hull, 1.0, 3.0).total_N;
  CHECK(r0 == Approx(riskaResistance(hull, 1.0, 0.0).c1_N).epsilon(1e-15));
  CHECK(r3 - r0 == Approx(3 * 181387.0).epsilon(1e-13));
}

TEST_CASE("Riska's resistance of the level_icebreaker hull matches a hand evaluation", "[fracture][riska]") {
  // docs/validation.md's hull: L 100, B 20, T 7 m, phi1 25 deg, alpha 30 deg; bow = the waterline entrance
  // (B/2) / tan(alpha) = 17.32 m, parallel midbody L - L_bow - 15 m of stern taper (scenarios/scene/hulls.hpp).
  // Oracle: a separate Python evaluation of PHYSICS.md §4.
  RiskaHull hull;
  hull.stem_angle_deg = 25;
  hull.bow_length_m = 10 / std::tan(30 * M_PI / 180);
  hull.parallel_length_m = 100 - hull.bow_length_m - 15;
  CHECK(riskaResistance(hull, 0.5, 1.0).total_N == Approx(291274.9402731099).epsilon(1e-12));
  CHECK(riskaResistance(hull, 0.8, 2.0).total_N == Approx(649037.0452819224).epsilon(1e-12));
  CHECK(riskaResistance(hull, 1.1, 3.0).total_N == Approx(1158813.0669664906).epsilon(1e-12));
  CHECK(riskaValidityViolations(hull).empty());
}

TEST_CASE("Riska's validity ranges name each parameter outside them", "[fracture][riska]") {
  RiskaHull hull;
  CHECK(riskaValidityViolations(hull).empty());
  hull.stem_angle_deg = 20;            // a sharper stem than the fitted ships
  hull.parallel_length_m = 80;         // L_par / L = 0.8
  const auto v = riskaValidityViolations(hull);
  REQUIRE(v.size() == 2);
  CHECK(v[0].find("phi1") != std::string::npos);
  CHECK(v[1].find("L_par/L") != std::string::npos);
}
