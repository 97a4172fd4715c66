#include "fracture/bending.hpp"

#include "fracture/detail/cgal_polygons.hpp"

#include <cmath>

namespace icetank {

namespace {
constexpr double kPi = 3.14159265358979323846;

Eigen::Vector2d stencilVertex(const Eigen::Vector2d& c, double theta, int n_wedges, double r, int i) {
  const double a = i * kPi / static_cast<double>(n_wedges);
  const double x = r * std::cos(a), y = r * std::sin(a);
  // Rotation by theta_crack, then translation to the crack start (Sec. 5.5.3).
  return {x * std::cos(theta) - y * std::sin(theta) + c.x(), x * std::sin(theta) + y * std::cos(theta) + c.y()};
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
    const fracture_detail::BooleanResult w =
        fracture_detail::polygonIntersection(polygon, wedgeTriangle(c, theta, n_wedges, r, i));
    if (!w.valid_input || w.has_holes) return out;
    for (const Polygon2& p : w.polygons) out.wedges.push_back(p);
  }
  out.ok = true;
  return out;
}

}  // namespace icetank
