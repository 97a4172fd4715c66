#include "fracture/bending.hpp"

#include "fracture/detail/cgal_polygons.hpp"
#include "fracture/detail/crack_geometry.hpp"
#include "kernels/math/constants.hpp"

#include <cmath>

namespace icetank {

namespace {

Eigen::Vector2d stencilVertex(const Eigen::Vector2d& c, double theta, int n_wedges, double r, int i) {
  const double a = i * kPi / static_cast<double>(n_wedges);
  const double x = r * std::cos(a), y = r * std::sin(a);
  // Rotation by theta_crack, then translation to the crack start (Sec. 5.5.3).
  return {x * std::cos(theta) - y * std::sin(theta) + c.x(), x * std::sin(theta) + y * std::cos(theta) + c.y()};
}
// Cheap pre-test before the exact intersection of a wedge triangle with the floe: when no edges meet or
// touch, the triangle is either wholly outside (no vertex of either inside the other) or wholly inside
// (its vertices inside the floe). Half of the triangles lie outside the floe, so this halves the exact work.
enum class Overlap { Disjoint, Inside, Unknown };
Overlap quickOverlap(const Polygon2& floe, const Polygon2& tri) {
  const std::size_t n = floe.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k)
      if (fracture_detail::segmentsIntersect(floe[i], floe[(i + 1) % n], tri[k], tri[(k + 1) % 3])) return Overlap::Unknown;
  const bool tri_in = fracture_detail::pointInPolygon(floe, tri[0]) && fracture_detail::pointInPolygon(floe, tri[1]) &&
                      fracture_detail::pointInPolygon(floe, tri[2]);
  if (tri_in) return Overlap::Inside;
  for (const Eigen::Vector2d& v : tri)
    if (fracture_detail::pointInPolygon(floe, v)) return Overlap::Unknown;
  if (fracture_detail::pointInPolygon(tri, floe[0])) return Overlap::Unknown;
  return Overlap::Disjoint;
}
}  // namespace

Polygon2 bendingStencil(const Eigen::Vector2d& c, double theta, int n_wedges, double r) {
  Polygon2 p;
  p.reserve(static_cast<std::size_t>(2 * n_wedges));
  for (int i = 0; i < 2 * n_wedges; ++i) p.push_back(stencilVertex(c, theta, n_wedges, r, i));
  return p;
}

Polygon2 wedgeTriangle(const Eigen::Vector2d& c, double theta, int n_wedges, double r, int i) {
  return {c, stencilVertex(c, theta, n_wedges, r, i), stencilVertex(c, theta, n_wedges, r, (i + 1) % (2 * n_wedges))};
}

BendingPieces bendPolygon(const Polygon2& polygon, const Eigen::Vector2d& c, double theta, int n_wedges, double r) {
  BendingPieces out;
  const Polygon2 stencil = bendingStencil(c, theta, n_wedges, r);
  const fracture_detail::BooleanResult rem = fracture_detail::polygonDifference(polygon, stencil);
  if (!rem.valid_input || rem.has_holes) return out;
  out.remnants = rem.polygons;
  for (int i = 0; i < 2 * n_wedges; ++i) {
    const Polygon2 tri = wedgeTriangle(c, theta, n_wedges, r, i);
    const Overlap quick = quickOverlap(polygon, tri);
    if (quick == Overlap::Disjoint) continue;
    if (quick == Overlap::Inside) {
      out.wedges.push_back(tri);
      continue;
    }
    const fracture_detail::BooleanResult w = fracture_detail::polygonIntersection(polygon, tri);
    if (!w.valid_input || w.has_holes) return out;
    for (const Polygon2& p : w.polygons) out.wedges.push_back(p);
  }
  out.ok = true;
  return out;
}

}  // namespace icetank
