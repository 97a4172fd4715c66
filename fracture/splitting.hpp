#pragma once
// Splitting fracture (Metrikin 2014 Sec. 5.5.2, Alg. 8-9, Fig. 21-24): a straight crack from the crack start
// along one of N_wedges + 1 directions splits the floe in two when its length lies between R_bending and
// S_k R_bending and both halves are valid.
#include "fracture/initiation.hpp"
#include "fracture/thresholds.hpp"
#include "kernels/geometry/polygon.hpp"

#include <array>

namespace icetank {

// A candidate straight crack across a polygon: from a boundary point on edge start_edge to one on end_edge.
struct SplitCrack {
  bool found = false;
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_m = Eigen::Vector2d::Zero();
  int start_edge = -1, end_edge = -1;
  double length_m = 0;
  double direction_rad = 0;   // polar angle of n_split
};

// Sec. 5.5.2: shoots rays from crack_start in the directions theta_crack + i pi / N (i = 0..N), intersects
// each with every edge (Alg. 8), merges hits closer than vertex_guard_m (a ray through a vertex), takes the
// hit nearest to crack_start as the start and the one with the smallest positive p = (r - start) . n_split
// as the end (this handles concave polygons, Fig. 22). Rays whose crack would run outside the polygon are
// skipped. Returns the shortest crack over all directions.
SplitCrack shortestSplitCrack(const Polygon2& polygon, const Eigen::Vector2d& crack_start_m, double crack_angle_rad,
                              int n_wedges, double vertex_guard_m);

// Fig. 24: the two polygons on either side of the crack, both CCW: start, vertices after start_edge up to
// end_edge, end; and end, vertices after end_edge up to start_edge, start.
std::array<Polygon2, 2> splitAlongCrack(const Polygon2& polygon, const SplitCrack& crack, double vertex_guard_m);

// Why a splitting test did or did not split.
enum class SplitOutcome : std::uint8_t { NoCrack, TooShort, TooLong, SelfIntersection, Flake, Narrow, Split };

// Result of trySplit: outcome, the crack tried and, when split, the two polygons.
struct SplitResult {
  SplitOutcome outcome = SplitOutcome::NoCrack;
  SplitCrack crack;
  std::array<Polygon2, 2> pieces;
};

// Full Sec. 5.5.2 test: shortest crack, criterion R_bending < length < S_k R_bending, then validity of both
// halves: no self-intersection, area >= flake_area_m2, OBB (Alg. 9) side ratio <= narrowness_ratio (R_size).
SplitResult trySplit(const Polygon2& polygon, const CrackInitiation& crack, double split_length_factor,
                     double narrowness_ratio, const FractureThresholds& thresholds);

}  // namespace icetank
