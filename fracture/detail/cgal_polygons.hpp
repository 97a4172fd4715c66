#pragma once
// The one place where fracture talks to CGAL (2D regular Boolean set operations and convex partition),
// on the exact-constructions kernel Epeck: the bending stencil of Sec. 5.5.3 cuts floes along nearly
// tangent and collinear edges, where floating-point booleans fail; fracture is not a hot loop, so exactness
// is affordable. Inputs and outputs are double polygons; results are rounded once, at the end.
#include "kernels/geometry/polygon.hpp"

#include <vector>

namespace icetank::fracture_detail {

// Outcome of a Boolean operation: the outer boundaries of the result (CCW) and whether any result polygon
// had holes (the fracture model has no holed floes, so callers reject such a fracture).
struct BooleanResult {
  std::vector<Polygon2> polygons;
  bool has_holes = false;
  bool valid_input = true;   // false when an input was not a simple polygon (nothing computed)
};

// a minus b (regular set difference, CGAL::difference).
BooleanResult polygonDifference(const Polygon2& a, const Polygon2& b);

// a intersected with b (regular set intersection, CGAL::intersection).
BooleanResult polygonIntersection(const Polygon2& a, const Polygon2& b);

// Convex pieces of a simple polygon whose union is the polygon (CGAL Partition_2: the optimal partition of
// Greene for up to kOptimalPartitionMaxVertices vertices, Hertel-Mehlhorn's approximation above). Collinear
// vertices are dropped first. A convex input comes back as one piece. Empty for a non-simple input.
std::vector<Polygon2> convexPartition(const Polygon2& polygon);

// Above this vertex count the O(n^4) optimal partition gives way to the O(n log n) approximation.
inline constexpr std::size_t kOptimalPartitionMaxVertices = 24;

}  // namespace icetank::fracture_detail
