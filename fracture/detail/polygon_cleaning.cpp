#include "fracture/detail/polygon_cleaning.hpp"

#include "fracture/detail/crack_geometry.hpp"

#include <cmath>

namespace icetank::fracture_detail {

CleaningResult cleanPolygon(const Polygon2& polygon, double min_edge_m, double kappa_limit) {
  CleaningResult r;
  Polygon2 p = polygon;
  bool removed = true;
  while (removed && p.size() >= 3) {
    removed = false;
    std::size_t i = 0;
    while (i < p.size() && p.size() >= 3) {
      const std::size_t n = p.size();
      const Eigen::Vector2d& prev = p[(i + n - 1) % n];
      const Eigen::Vector2d& next = p[(i + 1) % n];
      const Eigen::Vector2d e1 = next - p[i];
      const Eigen::Vector2d e0 = p[i] - prev;
      const double l1 = e1.norm(), l0 = e0.norm();
      // A zero-length incoming edge would make kappa undefined; that vertex is a duplicate, so it goes too.
      const double kappa = (l0 > 0 && l1 > 0) ? e1.dot(e0) / (l1 * l0) : 1.0;
      if (l1 < min_edge_m || kappa < -kappa_limit || kappa > kappa_limit) {
        p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
        ++r.removed_vertices;
        removed = true;
      } else {
        ++i;
      }
    }
  }
  if (p.size() >= 3 && hasSelfIntersection(p)) {
    // Sec. 5.5.4: cleaning failed, restore the pre-cleaning vertices.
    r.polygon = polygon;
    r.removed_vertices = 0;
    r.rolled_back = true;
    return r;
  }
  r.polygon = std::move(p);
  return r;
}

}  // namespace icetank::fracture_detail
