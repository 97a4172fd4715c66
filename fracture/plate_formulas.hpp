#pragma once
// Plate and beam formulas of the fracture model (shared/PHYSICS.md §1-3): the stresses that decide whether a
// breakable floe cracks radially (Metrikin 2014 Sec. 5.5.1) and then circumferentially (Sec. 5.5.3), and the
// classical solutions they are checked against. Pure functions of SI values, no state.
namespace icetank {

// Elastic constants of a floating ice plate: thickness, Young's modulus, Poisson ratio, foundation modulus.
struct PlateProperties {
  double thickness_m = 1.0;
  double youngs_modulus_Pa = 5e9;
  double poisson_ratio = 0.3;
  double foundation_modulus_Papm = 1025.0 * 9.81;   // k = rho_w g [Pa/m]
};

// Builds PlateProperties with k = rho_w g.
PlateProperties plateProperties(double thickness_m, double youngs_modulus_Pa, double poisson_ratio,
                                double water_density_kgpm3, double gravity_mps2 = 9.81);

// Flexural rigidity D = E h^3 / (12 (1 - nu^2)) [N m].
double flexuralRigidity_Nm(const PlateProperties& p);

// Characteristic length l = (D / k)^(1/4) [m].
double characteristicLength_m(const PlateProperties& p);

// Westergaard's equivalent radius b = sqrt(1.6 a^2 + h^2) - 0.675 h for a < 1.724 h, else a [m].
double equivalentLoadRadius_m(double load_radius_m, double thickness_m);

// §1, the formula as written for thin plates, evaluated at the radius given (no a -> b replacement) [Pa].
double edgeStressThinPlate_Pa(const PlateProperties& p, double load_N, double radius_m);

// §1: tension sigma_yy at the free edge under load P on a semicircle of radius a on the edge [Pa]
// (Westergaard 1948 edge formula as re-examined by Ioannides et al. 1985; a replaced by b when a < 1.724 h).
double edgeStress_Pa(const PlateProperties& p, double load_N, double load_radius_m);

// Radius of the semicircle with the patch's area, R_load = sqrt(2 A / pi) (Metrikin Sec. 5.5.1) [m].
double loadRadius_m(double patch_area_m2);

// §2, point load at the wedge tip: W''(xi) of Nevel's power series (xi = x / l, W''(0) = 1) [-].
double wedgePointLoadCurvature(double xi);

// §2, uniform load on the tip sector 0 <= x <= a, alpha = a / l in [0.005, 1] (clamped): the fitted
// stress factor S(alpha) of sigma_max = 6 P / (theta h^2) S(alpha) [-].
double wedgeStressFactor(double alpha);

// §2: xi_max(alpha), where the uniform-patch wedge stress peaks; R_bending = xi_max l [-].
double wedgePeakPosition(double alpha);

// §2: largest bending stress of one wedge of opening theta carrying wedge_load_N spread over its tip
// sector of radius a [Pa].
double wedgeMaxStress_Pa(const PlateProperties& p, double wedge_load_N, double wedge_angle_rad,
                         double load_radius_m);

// §2: radius of the circumferential crack, R_bending = xi_max(a / l) l [m].
double bendingRadius_m(const PlateProperties& p, double load_radius_m);

// §3: centre deflection of an infinite plate under a point load, w0 = P l^2 / (8 D) (Hertz) [m].
double hertzCentreDeflection_m(const PlateProperties& p, double load_N);

// §3: bottom stress under an interior circular load of radius a (Westergaard 1926) [Pa].
double interiorStress_Pa(const PlateProperties& p, double load_N, double load_radius_m);

// §3: beam on an elastic foundation, beta = (3 rho_w g / (E h^3))^(1/4) [1/m] (k from p).
double beamWavenumber_perm(const PlateProperties& p);

// §3: largest bending moment per width of a semi-infinite beam under end load V per width,
// |M|max = 0.3224 V / beta, at x = pi / (4 beta) [N m / m].
double beamMaxMoment_Nmpm(const PlateProperties& p, double end_load_Npm);

// §3: end load per width that breaks the semi-infinite beam, V_f = 0.68 sigma_f (k h^5 / E)^(1/4) [N/m].
double beamBreakingLoad_Npm(const PlateProperties& p, double sigma_f_Pa);

}  // namespace icetank
