#pragma once
// Bending fracture (Metrikin 2014 Sec. 5.5.3, Fig. 25-27): a circumferential crack of radius R_bending
// around the crack start cuts the floe into remnants (floe minus the segmented circle) and wedges (the
// circle's 2 N_wedges sector triangles intersected with the floe). The circle parts outside the floe are
// discarded.
#include "kernels/geometry/polygon.hpp"

#include <Eigen/Core>

#include <vector>

namespace icetank {

// Fig. 25: the segmented circle, vertices R (cos i alpha, sin i alpha), i = 0..2N-1, alpha = pi / N, rotated by
// theta_crack about and moved to the crack start. CCW.
Polygon2 bendingStencil(const Eigen::Vector2d& crack_start_m, double crack_angle_rad, int n_wedges, double radius_m);

// Wedge triangle i of the stencil: centre, vertex i, vertex i+1 (CCW).
Polygon2 wedgeTriangle(const Eigen::Vector2d& crack_start_m, double crack_angle_rad, int n_wedges, double radius_m,
                       int i);

// Pieces of a bending fracture (before cleaning): remnants of the floe and the wedges. ok = false when the
// Boolean operations could not be done (non-simple input) or a remnant has a hole (the stencil lies inside
// the floe, which a crack that starts at its edge cannot produce); then nothing breaks.
struct BendingPieces {
  bool ok = false;
  std::vector<Polygon2> remnants;
  std::vector<Polygon2> wedges;
};

// Cuts a CCW polygon with the stencil (CGAL exact Boolean operations; see fracture/detail/cgal_polygons.hpp).
BendingPieces bendPolygon(const Polygon2& polygon, const Eigen::Vector2d& crack_start_m, double crack_angle_rad,
                          int n_wedges, double radius_m);

}  // namespace icetank
