#pragma once
// 2D geometry of the crack tests (Metrikin 2014 Sec. 5.5.1-5.5.2, Alg. 6-9) on plain double polygons.
// Polygons are vertex lists, counter-clockwise, the closing edge implied (last -> first).
#include "kernels/geometry/polygon.hpp"

#include <Eigen/Core>

namespace icetank::fracture_detail {

// Alg. 6: the point of segment r1-r2 closest to p; r1 for a degenerate segment (|d|^2 < 1e-12 m^2) [m].
Eigen::Vector2d closestPointOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& r1, const Eigen::Vector2d& r2);

// The boundary point of a polygon closest to p: the point, the edge it lies on (edge k runs from vertex k
// to vertex k+1) and the distance [m]. Ties go to the lowest edge index (deterministic).
struct BoundaryPoint {
  Eigen::Vector2d point_m = Eigen::Vector2d::Zero();
  int edge = -1;
  double distance_m = 0;
};
BoundaryPoint closestBoundaryPoint(const Polygon2& polygon, const Eigen::Vector2d& p);

// Alg. 7: polar angle of the first crack, atan2(n_break) mapped to [0, 2 pi) minus pi/2 [rad].
double crackAngle_rad(const Eigen::Vector2d& n_break);

// Alg. 8: intersection of the line s + u d (d unit) with edge r1-r2. Returns false for parallel lines
// (|delta| < 1e-8 m) or when the edge parameter t leaves [-1e-8, 1 + 1e-8]; t is clamped to [0, 1].
// On success point_m is r1 + t (r2 - r1) and ray_u_m = (point - s) . d (negative behind s).
struct LineHit {
  Eigen::Vector2d point_m = Eigen::Vector2d::Zero();
  double edge_t = 0;
  double ray_u_m = 0;
  int edge = -1;
};
bool lineEdgeIntersection(const Eigen::Vector2d& s, const Eigen::Vector2d& d, const Eigen::Vector2d& r1,
                          const Eigen::Vector2d& r2, LineHit& hit);

// True when closed segments a1-a2 and b1-b2 share a point (touching counts), by orientation tests.
bool segmentsIntersect(const Eigen::Vector2d& a1, const Eigen::Vector2d& a2, const Eigen::Vector2d& b1,
                       const Eigen::Vector2d& b2);

// Sec. 5.5.2 validity check: does any edge meet a non-adjacent edge (or an adjacent one other than at
// their shared vertex)? O(n^2) in the vertex count of one polygon, which is small.
bool hasSelfIntersection(const Polygon2& polygon);

// Even-odd point-in-polygon test (points on the boundary may go either way).
bool pointInPolygon(const Polygon2& polygon, const Eigen::Vector2d& p);

// Alg. 9: side lengths (b_x, b_y) of the smallest-area bounding box aligned with one of the polygon's edges
// [m]. Unlike the paper's loop, every edge is tried (its loop skips the edge from vertex N-1 to N).
Eigen::Vector2d orientedBoundingBox_m(const Polygon2& polygon);

// Removes consecutive vertices closer than tolerance_m to their predecessor (also last vs first).
Polygon2 removeNearDuplicates(const Polygon2& polygon, double tolerance_m);

}  // namespace icetank::fracture_detail
