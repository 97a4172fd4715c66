#pragma once
// Small convex-polygon kit of the ice field generators: bounding boxes, the exact overlap test (separating
// axis theorem in 2D), clipping against half-planes and rectangles, area and centroid, and the flat polygon
// store the generators fill (one vertex buffer with offsets: no heap object per floe).
//
// Everything works on raw (pointer, count) ranges so the hot placement loops of Metrikin Sec. 4.3.2 run on
// stack buffers without allocating.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace icetank::icefield {

// Axis-aligned rectangle [x_min, x_max] x [y_min, y_max] [m].
struct Aabb2 {
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  double width() const { return x_max - x_min; }    // [m]
  double height() const { return y_max - y_min; }   // [m]
  double area() const { return width() * height(); }   // [m^2]
};

// Bounding box of n >= 1 points [m].
Aabb2 boundsOf(const Eigen::Vector2d* v, int n);

// True when the closed boxes share a point (touching counts, as for Boost.Geometry's `intersects`).
inline bool boxesOverlap(const Aabb2& a, const Aabb2& b) {
  return a.x_min <= b.x_max && b.x_min <= a.x_max && a.y_min <= b.y_max && b.y_min <= a.y_max;
}

// True when box `inner` lies in the interior of box `outer` (no shared boundary point).
inline bool boxStrictlyInside(const Aabb2& inner, const Aabb2& outer) {
  return inner.x_min > outer.x_min && inner.x_max < outer.x_max && inner.y_min > outer.y_min &&
         inner.y_max < outer.y_max;
}

// Exact overlap of two counter-clockwise convex polygons by the separating axis theorem: they are disjoint
// iff the projections on some edge normal of either polygon leave a gap. A zero gap (touching) counts as
// overlap, like the paper's Boost.Geometry `intersects` (Sec. 4.3.2), so placed floes never touch.
bool convexPolygonsOverlap(const Eigen::Vector2d* a, int na, const Eigen::Vector2d* b, int nb);

// Signed area [m^2] (shoelace, positive for counter-clockwise) and area centroid [m] of a simple polygon.
double signedAreaOf(const Eigen::Vector2d* v, int n);
Eigen::Vector2d centroidOf(const Eigen::Vector2d* v, int n);

// Clips a convex polygon to the half-plane normal . x <= offset (Sutherland-Hodgman, one plane).
// `out` needs room for n + 1 points; returns the output count (0 when nothing is left).
int clipToHalfPlane(const Eigen::Vector2d* in, int n, const Eigen::Vector2d& normal, double offset,
                    Eigen::Vector2d* out);

// Clips a convex polygon to a rectangle. `out` and `scratch` need room for n + 4 points; returns the count.
int clipToBox(const Eigen::Vector2d* in, int n, const Aabb2& box, Eigen::Vector2d* out, Eigen::Vector2d* scratch);

// Scales the points about `centre` by factor s (in place).
void scaleAbout(Eigen::Vector2d* v, int n, const Eigen::Vector2d& centre, double s);

// Side ratio of the rectangle with the same principal second moments (sqrt(I_max / I_min) of the area
// tensor; exactly a / b for an a x b rectangle). The dense generator's narrowness measure, cf. d_lim.
double equivalentAspectRatio(const Eigen::Vector2d* v, int n);

// Unit direction of the principal axis with the largest extent (the long axis of the equivalent rectangle).
Eigen::Vector2d principalLongAxis(const Eigen::Vector2d* v, int n);

// Polygons in one flat vertex buffer: polygon i is vertices_m[offset[i], offset[i+1]). World xy, CCW.
struct FlatPolygons {
  std::vector<Eigen::Vector2d> vertices_m;
  std::vector<std::uint32_t> offset{0};   // size() + 1 entries

  std::int64_t size() const { return static_cast<std::int64_t>(offset.size()) - 1; }   // polygon count
  int count(std::int64_t i) const { return static_cast<int>(offset[i + 1] - offset[i]); }   // vertices of i
  const Eigen::Vector2d* data(std::int64_t i) const { return vertices_m.data() + offset[i]; }
  // Appends a polygon of n vertices; returns its index.
  std::int64_t add(const Eigen::Vector2d* v, int n);
};

}  // namespace icetank::icefield
