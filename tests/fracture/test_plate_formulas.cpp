// Plate and beam formulas against the test values of shared/PHYSICS.md §1-3 and independent oracles.
#include <catch2/catch.hpp>

#include "fracture/plate_formulas.hpp"

#include <cmath>

using namespace icetank;

namespace {
// The PHYSICS.md test plate: nu = 0.3, rho_w = 1025, E = 5 GPa, h = 1 m.
PlateProperties testPlate(double h = 1.0) { return plateProperties(h, 5e9, 0.3, 1025.0, 9.81); }
}  // namespace

TEST_CASE("the characteristic length of the PHYSICS.md test plate is 14.6079 m", "[fracture][plate]") {
  CHECK(characteristicLength_m(testPlate()) == Approx(14.6079).margin(5e-5));
  // D = E h^3 / (12 (1 - nu^2)) by hand.
  CHECK(flexuralRigidity_Nm(testPlate()) == Approx(5e9 / (12 * 0.91)).epsilon(1e-14));
}

TEST_CASE("the edge stress formula gives the PHYSICS.md values 554.93 kPa and 451.66 kPa", "[fracture][plate]") {
  // PHYSICS.md §1 test values are the formula evaluated with the load radius itself.
  const PlateProperties p = testPlate();
  CHECK(edgeStressThinPlate_Pa(p, 1e5, 0.5) == Approx(554.93e3).margin(5.0));
  CHECK(edgeStressThinPlate_Pa(p, 1e5, 1.0) == Approx(451.66e3).margin(5.0));
}

TEST_CASE("the edge stress ratio sigma h^2 / P follows the formula and the numerical plate solution",
          "[fracture][plate]") {
  const PlateProperties p = testPlate();
  const double l = characteristicLength_m(p);
  const double ratio[] = {0.05, 0.1, 0.2, 0.5};
  const double formula[] = {4.984, 3.956, 2.943, 1.655};    // PHYSICS.md §1, "the formula gives"
  const double numerical[] = {4.987, 3.960, 2.949, 1.678};  // PHYSICS.md §1, numerical plate solution
  for (int i = 0; i < 4; ++i) {
    const double s = edgeStressThinPlate_Pa(p, 1.0, ratio[i] * l);   // P = 1 N, h = 1 m
    CHECK(s == Approx(formula[i]).margin(6e-4));   // 1.655 is 1.65446 rounded up; the rest agree to 5e-4
    CHECK(s == Approx(numerical[i]).epsilon(0.015));
  }
}

TEST_CASE("a load radius below 1.724 h is replaced by Westergaard's b in the edge stress", "[fracture][plate]") {
  const PlateProperties p = testPlate();
  CHECK(equivalentLoadRadius_m(0.5, 1.0) == Approx(std::sqrt(1.4) - 0.675).epsilon(1e-14));
  CHECK(equivalentLoadRadius_m(2.0, 1.0) == 2.0);
  // b is continuous at the switch within 1 %: sqrt(1.6 * 1.724^2 + 1) - 0.675 = 1.7234.
  CHECK(equivalentLoadRadius_m(1.724 - 1e-9, 1.0) == Approx(1.724).epsilon(0.01));
  CHECK(edgeStress_Pa(p, 1e5, 0.5) == Approx(edgeStressThinPlate_Pa(p, 1e5, std::sqrt(1.4) - 0.675)).epsilon(1e-14));
  CHECK(edgeStress_Pa(p, 1e5, 3.0) == edgeStressThinPlate_Pa(p, 1e5, 3.0));
  CHECK(loadRadius_m(M_PI / 2) == Approx(1.0).epsilon(1e-15));   // semicircle of radius 1 has area pi/2
}

TEST_CASE("the wedge point-load curvature W'' matches the PHYSICS.md series values", "[fracture][plate]") {
  const double xi[] = {0, 0.1, 0.5, 1, 1.5, 2, 3};
  const double w2[] = {1, 0.99650, 0.92658, 0.76536, 0.58041, 0.40862, 0.16103};
  for (int i = 0; i < 7; ++i) CHECK(wedgePointLoadCurvature(xi[i]) == Approx(w2[i]).margin(6e-6));
}

TEST_CASE("the uniform-patch wedge fit matches the tabulated S(alpha) and xi_max(alpha)", "[fracture][plate]") {
  const double alpha[] = {0.01, 0.05, 0.1, 0.5, 1};
  const double S[] = {0.9537, 0.8687, 0.7965, 0.4758, 0.2702};
  const double xi[] = {0.2196, 0.3925, 0.5115, 1.0354, 1.5415};
  for (int i = 0; i < 5; ++i) {
    CHECK(wedgeStressFactor(alpha[i]) == Approx(S[i]).epsilon(4e-4));    // fit error < 0.04 %
    CHECK(wedgePeakPosition(alpha[i]) == Approx(xi[i]).epsilon(1.5e-3)); // fit error < 0.15 %
  }
  // Outside [0.005, 1] the fit is clamped, not extrapolated.
  CHECK(wedgeStressFactor(10.0) == wedgeStressFactor(1.0));
  CHECK(wedgePeakPosition(1e-6) == wedgePeakPosition(0.005));
}

TEST_CASE("the wedge stress is 6 P S(alpha) / (theta h^2) and R_bending is xi_max l", "[fracture][plate]") {
  const PlateProperties p = testPlate(0.5);
  const double l = characteristicLength_m(p);
  const double a = 0.1 * l, theta = M_PI / 4, P = 2e4;
  CHECK(wedgeMaxStress_Pa(p, P, theta, a) == Approx(6 * P / (theta * 0.25) * 0.7965).epsilon(4e-4));
  CHECK(bendingRadius_m(p, a) == Approx(0.5115 * l).epsilon(1.5e-3));
}

TEST_CASE("the Hertz centre deflection equals the Hankel-transform integral of the plate", "[fracture][plate]") {
  // w(0) = P / (2 pi D) * integral_0^inf s / (s^4 + l^-4) ds; with s = x / l the integral is l^2 * pi / 4.
  // Brute force: Simpson's rule on [0, 400] plus the 1 / (2 X^2) tail.
  const PlateProperties p = testPlate(0.8);
  const double l = characteristicLength_m(p), D = flexuralRigidity_Nm(p), P = 3e5;
  const int n = 400000;
  const double X = 400.0, dx = X / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double x = i * dx;
    const double f = x / (x * x * x * x + 1.0);
    sum += (i == 0 || i == n) ? f : (i % 2 ? 4 * f : 2 * f);
  }
  const double integral = sum * dx / 3.0 + 1.0 / (2.0 * X * X);
  const double w0 = P / (2 * M_PI * D) * l * l * integral;
  CHECK(hertzCentreDeflection_m(p, P) == Approx(w0).epsilon(1e-8));
}

TEST_CASE("the interior stress agrees with Westergaard's 0.275 log10 form at nu = 0.15", "[fracture][plate]") {
  // Westergaard (1926) also wrote sigma = 0.275 (1 + nu) P / h^2 log10(E h^3 / (k b^4)), exact for nu = 0.15.
  const PlateProperties p = plateProperties(1.0, 5e9, 0.15, 1025.0, 9.81);
  for (double a : {0.3, 1.0, 3.0}) {
    const double b = equivalentLoadRadius_m(a, 1.0);
    const double alt = 0.275 * 1.15 * 1e5 * std::log10(5e9 / (1025.0 * 9.81 * b * b * b * b));
    CHECK(interiorStress_Pa(p, 1e5, a) == Approx(alt).epsilon(1e-3));
  }
}

TEST_CASE("the semi-infinite beam peaks at 0.3224 V / beta at pi / (4 beta) and breaks at V_f", "[fracture][plate]") {
  const PlateProperties p = testPlate(0.6);
  const double beta = beamWavenumber_perm(p), V = 1e4;
  CHECK(beta == Approx(std::pow(3 * 1025 * 9.81 / (5e9 * 0.216), 0.25)).epsilon(1e-14));
  // Brute force over the closed-form moment M(x) = (V / beta) e^(-beta x) sin(beta x).
  double best = 0, x_best = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double x = i * (10.0 / beta) / 200000;
    const double m = V / beta * std::exp(-beta * x) * std::sin(beta * x);
    if (m > best) { best = m; x_best = x; }
  }
  CHECK(beamMaxMoment_Nmpm(p, V) == Approx(best).epsilon(1e-4));
  CHECK(x_best == Approx(M_PI / (4 * beta)).epsilon(1e-3));
  // At V_f the largest bending stress 6 M / h^2 reaches sigma_f (0.68 is rounded: 0.1 %).
  const double sf = 5e5;
  const double vf = beamBreakingLoad_Npm(p, sf);
  CHECK(6 * beamMaxMoment_Nmpm(p, vf) / (0.36) == Approx(sf).epsilon(1e-3));
}
