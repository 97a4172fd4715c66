#pragma once
// Fracture initiation (Metrikin 2014 Sec. 5.5.1): does the vertical load of a crushing patch nucleate a
// radial crack (Westergaard edge stress, PHYSICS.md §1), and if so where does it start, in which direction
// does it run, and what would the wedges of a circumferential crack be (PHYSICS.md §2).
#include "fracture/plate_formulas.hpp"
#include "kernels/geometry/polygon.hpp"

#include <Eigen/Core>

namespace icetank {

// What fracture needs of a crushing patch (solver/crushing_patches.hpp), in the world frame.
struct PatchLoad {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();   // f_ice, the load on the ice
  double area_m2 = 0;                                   // A_patch
  Eigen::Vector2d load_point_m = Eigen::Vector2d::Zero();   // vertical load application point (xy)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();     // patch normal, from the ice into the vessel
};

// The state of a nucleated crack and the numbers the splitting and bending tests use.
struct CrackInitiation {
  bool radial_crack = false;       // sigma_yy >= sigma_f
  double load_N = 0;               // P = |f_ice,z|
  double load_radius_m = 0;        // R_load = sqrt(2 A_patch / pi)
  double edge_stress_Pa = 0;       // sigma_yy, PHYSICS.md §1
  int n_wedges = 3;                // N_wedges, drawn uniformly in 3..5
  double wedge_angle_rad = 0;      // alpha_wedge = pi / N_wedges
  double wedge_stress_Pa = 0;      // sigma_max of one wedge carrying P / N_wedges, PHYSICS.md §2
  double bending_radius_m = 0;     // R_bending = xi_max(R_load / l) l
  Eigen::Vector2d n_break = Eigen::Vector2d::Zero();        // crack propagation direction, unit, into the ice
  Eigen::Vector2d crack_start_m = Eigen::Vector2d::Zero();  // Alg. 6 point, moved by crack_inset_m
  int start_edge = -1;             // polygon edge of the Alg. 6 point
  double crack_angle_rad = 0;      // theta_crack of Alg. 7
};

// Evaluates the radial-crack criterion of a patch against an ice polygon (CCW, world xy) and, when the crack
// forms, its start, direction and wedge numbers. n_break = -(n_xy / |n_xy|) (Sec. 5.5.1); when the patch
// normal is vertical the inward normal of the nearest edge is used instead. The start point is moved by
// crack_inset_m along -n_break, as the paper writes it: off the ice edge towards the hull, so that neither the
// splitting rays nor the bending stencil start exactly on the boundary.
CrackInitiation initiateCrack(const Polygon2& outline_m, const PatchLoad& load, const PlateProperties& plate,
                              double sigma_f_Pa, int n_wedges, double crack_inset_m);

}  // namespace icetank
