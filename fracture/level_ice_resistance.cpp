#include "fracture/level_ice_resistance.hpp"

#include <cmath>

namespace icetank {

double lindqvistNormalAngle_rad(const LindqvistHull& hull) {
  return std::atan(std::tan(hull.stem_angle_rad) / std::sin(hull.entrance_half_angle_rad));
}

LindqvistResistance lindqvistResistance(const LindqvistHull& hull, const LindqvistIce& ice, double v) {
  const double phi = hull.stem_angle_rad, alpha = hull.entrance_half_angle_rad;
  const double psi = lindqvistNormalAngle_rad(hull);
  const double mu = ice.friction, h = ice.thickness_m, g = ice.gravity_mps2, sf = ice.sigma_f_Pa;
  const double B = hull.beam_m, T = hull.draft_m, L = hull.length_m;
  const double nu = ice.poisson_ratio;
  LindqvistResistance r;
  // Crushing at the stem: the vertical force that breaks the edge, carried over to the horizontal through
  // the stem angle with friction (Lindqvist 1989, eq. for R_c).
  r.crushing_N = 0.5 * sf * h * h * (std::tan(phi) + mu * std::cos(phi) / std::cos(psi)) /
                 (1.0 - mu * std::sin(phi) / std::cos(psi));
  // Bending: the square root is the characteristic length over h^(3/4) (E / (12 (1 - nu^2) g rho_w));
  // published snippets that replace it by a constant are wrong (PHYSICS.md §4).
  const double sqrt_term = std::sqrt(ice.youngs_modulus_Pa / (12.0 * (1.0 - nu * nu) * g * ice.water_density_kgpm3));
  r.bending_N = 27.0 / 64.0 * sf * B * std::pow(h, 1.5) / sqrt_term *
                (std::tan(psi) + mu * std::cos(phi) / (std::sin(alpha) * std::cos(psi))) * (1.0 + 1.0 / std::cos(psi));
  // Submersion of the broken pieces under the hull: buoyancy of the pushed-down ice and its friction.
  const double root = std::sqrt(1.0 / (std::sin(phi) * std::sin(phi)) + 1.0 / (std::tan(alpha) * std::tan(alpha)));
  r.submersion_N = (ice.water_density_kgpm3 - ice.ice_density_kgpm3) * g * h * B *
                   (T * (B + T) / (B + 2.0 * T) +
                    mu * (0.7 * L - T / std::tan(phi) - B / (4.0 * std::tan(alpha)) + T * std::cos(phi) * std::cos(psi) * root));
  r.total_N = (r.crushing_N + r.bending_N) * (1.0 + 1.4 * v / std::sqrt(g * h)) +
              r.submersion_N * (1.0 + 9.4 * v / std::sqrt(g * L));
  return r;
}

}  // namespace icetank
