#pragma once
// Lindqvist (1989) level-ice resistance of a ship (shared/PHYSICS.md §4). It validates full simulations
// (tests and docs/validation.md compare the simulated mean resistance with it); the model itself never uses it.
namespace icetank {

// Main dimensions and bow angles of the hull, as Lindqvist's formula needs them.
struct LindqvistHull {
  double length_m = 100;                // L, waterline length
  double beam_m = 20;                   // B
  double draft_m = 6;                   // T
  double stem_angle_rad = 0.5;          // phi, stem to the horizontal
  double entrance_half_angle_rad = 0.4; // alpha, waterline entrance half-angle
};

// Ice sheet and contact data of the formula.
struct LindqvistIce {
  double thickness_m = 1;               // h
  double sigma_f_Pa = 5e5;              // flexural strength
  double youngs_modulus_Pa = 5e9;       // E
  double poisson_ratio = 0.3;           // nu
  double ice_density_kgpm3 = 900;       // rho_i
  double water_density_kgpm3 = 1025;    // rho_w
  double friction = 0.1;                // mu, ice-hull
  double gravity_mps2 = 9.81;           // g
};

// The three components and the speed-corrected total.
struct LindqvistResistance {
  double crushing_N = 0;    // R_c
  double bending_N = 0;     // R_b
  double submersion_N = 0;  // R_s
  double total_N = 0;       // R at the given speed
};

// psi = arctan(tan phi / sin alpha), the normal angle of the bow at the stem [rad].
double lindqvistNormalAngle_rad(const LindqvistHull& hull);

// R_c, R_b, R_s and R = (R_c + R_b)(1 + 1.4 v / sqrt(g h)) + R_s (1 + 9.4 v / sqrt(g L)) at speed v [N].
LindqvistResistance lindqvistResistance(const LindqvistHull& hull, const LindqvistIce& ice, double speed_mps);

}  // namespace icetank
