#pragma once
// Shape clean-up of newly broken pieces (Metrikin 2014 Sec. 5.5.4): Alg. 10 (short edges, spikes, smooth
// corners) with rollback on self-intersection, and Alg. 11 (convexity).
#include "kernels/geometry/polygon.hpp"

namespace icetank::fracture_detail {

// Result of cleanPolygon: the polygon (cleaned, or the input when cleaning was rolled back), how many
// vertices were removed, and whether the rollback happened.
struct CleaningResult {
  Polygon2 polygon;
  int removed_vertices = 0;
  bool rolled_back = false;
};

// Alg. 10: repeatedly deletes vertex i when the edge to vertex i+1 is shorter than min_edge_m, or when the
// unit edges into and out of it have a dot product kappa < -0.99 (a spike) or kappa > 0.99 (a nearly straight
// corner, under ~8 degrees). Stops below 3 vertices (the caller then deletes the piece). When the cleaned
// polygon intersects itself the original vertices are restored (rolled_back = true).
CleaningResult cleanPolygon(const Polygon2& polygon, double min_edge_m, double kappa_limit = 0.99);

// Alg. 11 (the convexity test) is icetank::isConvex, kernels/geometry/polygon.hpp: one test for every stage.

}  // namespace icetank::fracture_detail
