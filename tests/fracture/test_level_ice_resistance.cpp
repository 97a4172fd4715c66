// Lindqvist (1989) level-ice resistance (shared/PHYSICS.md §4).
#include <catch2/catch.hpp>

#include "fracture/level_ice_resistance.hpp"
#include "level_icebreaker_hull.hpp"

#include <cmath>

using namespace icetank;

namespace {
LindqvistHull hull() {
  LindqvistHull h;
  h.length_m = 100;
  h.beam_m = 20;
  h.draft_m = 6;
  h.stem_angle_rad = 30 * M_PI / 180;
  h.entrance_half_angle_rad = 25 * M_PI / 180;
  return h;
}
}  // namespace

TEST_CASE("Lindqvist's resistance components match a hand evaluation of the formulas", "[fracture][lindqvist]") {
  // Oracle: the PHYSICS.md §4 formulas evaluated independently (Python, double precision) for
  // L = 100, B = 20, T = 6 m, phi = 30 deg, alpha = 25 deg, h = 1 m, sigma_f = 0.5 MPa, E = 5 GPa, mu = 0.1, v = 2 m/s.
  const LindqvistResistance r = lindqvistResistance(hull(), LindqvistIce{}, 2.0);
  CHECK(lindqvistNormalAngle_rad(hull()) == Approx(0.9389175033845313).epsilon(1e-13));
  CHECK(r.crushing_N == Approx(197730.48381424672).epsilon(1e-12));
  CHECK(r.bending_N == Approx(91204.79047414193).epsilon(1e-12));
  CHECK(r.submersion_N == Approx(261522.7312538755).epsilon(1e-12));
  CHECK(r.total_N == Approx(965733.6495586137).epsilon(1e-12));
}

TEST_CASE("without friction the crushing term is 0.5 sigma_f h^2 tan(phi)", "[fracture][lindqvist]") {
  LindqvistIce ice;
  ice.friction = 0;
  const LindqvistResistance r = lindqvistResistance(hull(), ice, 0.0);
  CHECK(r.crushing_N == Approx(0.5 * 5e5 * std::tan(30 * M_PI / 180)).epsilon(1e-14));
  // At zero speed the total is the plain sum.
  CHECK(r.total_N == Approx(r.crushing_N + r.bending_N + r.submersion_N).epsilon(1e-14));
}

TEST_CASE("the bending term scales with h^1.5 over sqrt(E) and with the flexural strength", "[fracture][lindqvist]") {
  LindqvistIce a, b;
  b.thickness_m = 2 * a.thickness_m;
  b.youngs_modulus_Pa = 4 * a.youngs_modulus_Pa;
  b.sigma_f_Pa = 3 * a.sigma_f_Pa;
  const double ra = lindqvistResistance(hull(), a, 0).bending_N, rb = lindqvistResistance(hull(), b, 0).bending_N;
  CHECK(rb / ra == Approx(3 * std::pow(2.0, 1.5) / 2.0).epsilon(1e-13));
}

TEST_CASE("Lindqvist's resistance of the level_icebreaker hull matches a hand evaluation", "[fracture][lindqvist]") {
  // The hull and ice of docs/validation.md (L = 100, B = 20, T = 7 m, phi = 25 deg, alpha = 30 deg, mu = 0.1,
  // sigma_f = 0.5 MPa, E = 5 GPa) at h = 0.8 m. Oracle: tools/validate_lindqvist.py (Python, double
  // precision, its own --self-test checks it on the case above), which makes the table of docs/validation.md.
  const LindqvistHull h = test::levelIcebreakerHull();
  LindqvistIce ice;
  ice.thickness_m = 0.8;
  CHECK(lindqvistNormalAngle_rad(h) == Approx(0.7505451866153325).epsilon(1e-13));
  const LindqvistResistance r1 = lindqvistResistance(h, ice, 1.0), r3 = lindqvistResistance(h, ice, 3.0);
  CHECK(r1.crushing_N == Approx(100229.87774542306).epsilon(1e-12));
  CHECK(r1.bending_N == Approx(39533.744230236814).epsilon(1e-12));
  CHECK(r1.submersion_N == Approx(226653.2145147995).epsilon(1e-12));
  CHECK(r1.total_N == Approx(504285.93479032756).epsilon(1e-12));
  CHECK(r3.total_N == Approx(780024.131390064).epsilon(1e-12));
  // The speed correction is linear in v: R(2) is the mean of R(1) and R(3).
  CHECK(lindqvistResistance(h, ice, 2.0).total_N == Approx(0.5 * (r1.total_N + r3.total_N)).epsilon(1e-13));
}
