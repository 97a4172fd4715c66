#pragma once
// Generation of the broken ice floes (Metrikin 2014 Sec. 5.5.4): the raw polygons of a split or bending
// fracture are cleaned (Alg. 10, rollback on self-intersection), pieces under 3 vertices or the flake area are
// deleted, concave ones are decomposed into convex pieces of one body (Alg. 11 + CGAL Partition_2), and each
// becomes a FloeSpec with the parent's material and the rigid-body velocity of the parent at its centroid.
#include "fracture/thresholds.hpp"
#include "kernels/geometry/polygon.hpp"
#include "kernels/world/floes.hpp"

#include <vector>

namespace icetank {

// The cleaned pieces of one fracture and the area book-keeping: raw = kept + discarded, where discarded is
// the flakes deleted plus what cleaning trimmed (positive or negative) [m^2].
struct FinishedPieces {
  std::vector<Polygon2> polygons;                      // CCW, cleaned, each >= flake area
  std::vector<std::vector<Polygon2>> convex_pieces;    // per polygon: empty when convex, else its pieces
  double raw_area_m2 = 0;
  double kept_area_m2 = 0;
  double discarded_area_m2 = 0;
  int flakes_deleted = 0;
};

// Cleans, filters and decomposes the raw polygons, in their order. Convex pieces below triangle_area_m2 are
// dropped (Sec. 5.5.4: degenerate collision shapes); a concave polygon that cannot be partitioned is deleted.
FinishedPieces finishPieces(const std::vector<Polygon2>& raw, const FractureThresholds& thresholds);

// The parent of a broken piece: what the child inherits (material, thickness, strengths, motion).
struct ParentState {
  FloeId id = kNoParent;               // kNoParent for level ice
  std::uint16_t generation = 0;
  std::uint32_t flags = 0;             // kFloeFromLevelIce is inherited
  double thickness_m = 1;
  double density_kgpm3 = 900;
  double sigma_f_Pa = 5e5, sigma_c_Pa = 2e6;
  std::uint16_t material = 0;
  Eigen::Vector3d center_of_mass_m = Eigen::Vector3d::Zero();   // world; its z becomes the children's
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
};

// A child floe: v_new = v_old + Omega x (r_new - r_old) at the piece's centroid r_new (Sec. 5.5.4), same Omega,
// thickness, density, strengths, material; parent id; generation + 1; breakable when
// area > breakable_length_ratio h^2 (Sec. 5.2).
FloeSpec childFloeSpec(const Polygon2& outline_m, const std::vector<Polygon2>& convex_pieces_m,
                       const ParentState& parent, double breakable_length_ratio);

}  // namespace icetank
