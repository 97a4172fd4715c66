#include "fracture/plate_formulas.hpp"

#include "kernels/math/constants.hpp"

#include <algorithm>
#include <cmath>

namespace icetank {

namespace {
constexpr double kEulerGamma = 0.5772;   // as PHYSICS.md §3 writes it
}  // namespace

PlateProperties plateProperties(double thickness_m, double youngs_modulus_Pa, double poisson_ratio,
                                double water_density_kgpm3, double gravity_mps2) {
  PlateProperties p;
  p.thickness_m = thickness_m;
  p.youngs_modulus_Pa = youngs_modulus_Pa;
  p.poisson_ratio = poisson_ratio;
  p.foundation_modulus_Papm = water_density_kgpm3 * gravity_mps2;
  return p;
}

double flexuralRigidity_Nm(const PlateProperties& p) {
  const double h = p.thickness_m;
  return p.youngs_modulus_Pa * h * h * h / (12.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
}

double characteristicLength_m(const PlateProperties& p) {
  return std::pow(flexuralRigidity_Nm(p) / p.foundation_modulus_Papm, 0.25);
}

double equivalentLoadRadius_m(double a, double h) {
  // Westergaard's correction: thin-plate theory overestimates the stress under a load smaller than ~1.7 h,
  // where shear deformation spreads it; b is the radius that gives the thick-plate stress.
  if (a >= 1.724 * h) return a;
  return std::sqrt(1.6 * a * a + h * h) - 0.675 * h;
}

double edgeStressThinPlate_Pa(const PlateProperties& p, double P, double r) {
  const double h = p.thickness_m, nu = p.poisson_ratio, E = p.youngs_modulus_Pa, k = p.foundation_modulus_Papm;
  const double l = characteristicLength_m(p);
  const double r4 = r * r * r * r;
  const double bracket = std::log(E * h * h * h / (100.0 * k * r4)) + 3.84 - 4.0 * nu / 3.0 + (1.0 + 2.0 * nu) * r / (2.0 * l);
  return 3.0 * (1.0 + nu) * P / (kPi * (3.0 + nu) * h * h) * bracket;
}

double edgeStress_Pa(const PlateProperties& p, double P, double a) {
  // PHYSICS.md §1: the replacement a -> b applies to every occurrence of a (the formula is then written in b).
  return edgeStressThinPlate_Pa(p, P, equivalentLoadRadius_m(a, p.thickness_m));
}

double loadRadius_m(double patch_area_m2) { return std::sqrt(2.0 * std::max(patch_area_m2, 0.0) / kPi); }

double wedgePointLoadCurvature(double xi) {
  // Nevel (1961): (xi W'')'' + xi W = 0 away from the tip; W = sum a_n xi^n with
  // a_{n+4} = -a_n / ((n+4)(n+3)^2(n+2)). a_2 = 1/2 normalises W''(0) = 1 (the tip moment balance);
  // a_0, a_1 are fixed by decay at infinity (values from PHYSICS.md §2). The series is entire; its terms
  // fall off like xi^(4m) / (4m)!^2-ish, so 40 blocks of 4 reach double precision for xi < 10.
  double a[4] = {2.188440, -1.854075, 0.5, 0.0};
  double sum = 0.0;
  for (int n = 0; n < 400; n += 4) {
    double block = 0.0;
    for (int r = 0; r < 4; ++r) {
      const int m = n + r;
      if (m >= 2) block += static_cast<double>(m) * static_cast<double>(m - 1) * a[r] * std::pow(xi, m - 2);
    }
    sum += block;
    for (int r = 0; r < 4; ++r) {
      const double m = static_cast<double>(n + r);
      a[r] = -a[r] / ((m + 4.0) * (m + 3.0) * (m + 3.0) * (m + 2.0));
    }
    if (n > 8 && std::abs(block) <= 1e-17 * std::max(1.0, std::abs(sum))) break;
  }
  return sum;
}

double wedgeStressFactor(double alpha) {
  // Fit of the uniform tip-sector solution, t = alpha^(1/3), valid for 0.005 <= alpha <= 1 (PHYSICS.md §2).
  const double t = std::cbrt(std::clamp(alpha, 0.005, 1.0));
  return std::exp(-(1.05081 * t * t - 0.20466 * t * t * t + 0.46221 * t * t * t * t));
}

double wedgePeakPosition(double alpha) {
  const double t = std::cbrt(std::clamp(alpha, 0.005, 1.0));
  return t * (0.95204 + 0.36456 * t - 0.36422 * t * t + 0.58755 * t * t * t);
}

double wedgeMaxStress_Pa(const PlateProperties& p, double wedge_load_N, double theta, double a) {
  const double h = p.thickness_m;
  const double alpha = a / characteristicLength_m(p);
  return 6.0 * wedge_load_N / (theta * h * h) * wedgeStressFactor(alpha);
}

double bendingRadius_m(const PlateProperties& p, double a) {
  const double l = characteristicLength_m(p);
  return wedgePeakPosition(a / l) * l;
}

double hertzCentreDeflection_m(const PlateProperties& p, double P) {
  const double l = characteristicLength_m(p);
  return P * l * l / (8.0 * flexuralRigidity_Nm(p));
}

double interiorStress_Pa(const PlateProperties& p, double P, double a) {
  const double h = p.thickness_m, nu = p.poisson_ratio;
  const double b = equivalentLoadRadius_m(a, h);
  const double l = characteristicLength_m(p);
  return 3.0 * (1.0 + nu) * P / (2.0 * kPi * h * h) * (std::log(2.0 * l / b) + 0.5 - kEulerGamma);
}

double beamWavenumber_perm(const PlateProperties& p) {
  const double h = p.thickness_m;
  // beta^4 = k / (4 E I) with I = h^3 / 12 per width: beams have no (1 - nu^2).
  return std::pow(3.0 * p.foundation_modulus_Papm / (p.youngs_modulus_Pa * h * h * h), 0.25);
}

double beamMaxMoment_Nmpm(const PlateProperties& p, double V) {
  // M(x) = -(V / beta) e^(-beta x) sin(beta x); its extreme at beta x = pi/4 is e^(-pi/4) / sqrt(2) = 0.3224.
  return 0.3224 * V / beamWavenumber_perm(p);
}

double beamBreakingLoad_Npm(const PlateProperties& p, double sigma_f_Pa) {
  const double h = p.thickness_m;
  return 0.68 * sigma_f_Pa * std::pow(p.foundation_modulus_Papm * h * h * h * h * h / p.youngs_modulus_Pa, 0.25);
}

}  // namespace icetank
