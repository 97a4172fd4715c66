#include "fracture/detail/cgal_polygons.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/partition_2.h>

#include <iterator>
#include <list>

namespace icetank::fracture_detail {

namespace {
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using CgalPolygon = CGAL::Polygon_2<Kernel>;
using CgalPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

// Converts and orients counter-clockwise; drops exactly repeated consecutive vertices, which CGAL rejects.
CgalPolygon toCgal(const Polygon2& p) {
  CgalPolygon out;
  for (const Eigen::Vector2d& v : p) {
    const Point q(v.x(), v.y());
    if (out.size() > 0 && *(out.vertices_end() - 1) == q) continue;
    out.push_back(q);
  }
  while (out.size() > 1 && *out.vertices_begin() == *(out.vertices_end() - 1)) out.erase(out.vertices_end() - 1);
  if (out.size() >= 3 && out.is_simple() && out.orientation() == CGAL::CLOCKWISE) out.reverse_orientation();
  return out;
}

template <class Range>
Polygon2 toDouble(const Range& r) {
  Polygon2 out;
  for (auto it = r.vertices_begin(); it != r.vertices_end(); ++it)
    out.emplace_back(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
  return out;
}

bool usable(const CgalPolygon& p) { return p.size() >= 3 && p.is_simple(); }

BooleanResult collect(const std::list<CgalPolygonWithHoles>& result) {
  BooleanResult r;
  for (const CgalPolygonWithHoles& pwh : result) {
    if (pwh.number_of_holes() > 0) r.has_holes = true;
    r.polygons.push_back(toDouble(pwh.outer_boundary()));
  }
  return r;
}
}  // namespace

BooleanResult polygonDifference(const Polygon2& a, const Polygon2& b) {
  const CgalPolygon pa = toCgal(a), pb = toCgal(b);
  if (!usable(pa) || !usable(pb)) return BooleanResult{{}, false, false};
  std::list<CgalPolygonWithHoles> out;
  CGAL::difference(pa, pb, std::back_inserter(out));
  return collect(out);
}

BooleanResult polygonIntersection(const Polygon2& a, const Polygon2& b) {
  const CgalPolygon pa = toCgal(a), pb = toCgal(b);
  if (!usable(pa) || !usable(pb)) return BooleanResult{{}, false, false};
  std::list<CgalPolygonWithHoles> out;
  CGAL::intersection(pa, pb, std::back_inserter(out));
  return collect(out);
}

std::vector<Polygon2> convexPartition(const Polygon2& polygon) {
  using Traits = CGAL::Partition_traits_2<Kernel>;
  CgalPolygon p = toCgal(polygon);
  if (!usable(p)) return {};
  // Drop collinear vertices (exact test): the partition algorithms want every vertex to be a corner.
  CgalPolygon corners;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& prev = p[(i + n - 1) % n];
    const Point& cur = p[i];
    const Point& next = p[(i + 1) % n];
    if (!CGAL::collinear(prev, cur, next)) corners.push_back(cur);
  }
  if (corners.size() < 3) return {};
  if (corners.is_convex()) return {toDouble(corners)};
  std::list<Traits::Polygon_2> parts;
  if (corners.size() <= kOptimalPartitionMaxVertices)
    CGAL::optimal_convex_partition_2(corners.vertices_begin(), corners.vertices_end(), std::back_inserter(parts),
                                     Traits());
  else
    CGAL::approx_convex_partition_2(corners.vertices_begin(), corners.vertices_end(), std::back_inserter(parts),
                                    Traits());
  std::vector<Polygon2> out;
  out.reserve(parts.size());
  for (const Traits::Polygon_2& part : parts) out.push_back(toDouble(part));
  return out;
}

}  // namespace icetank::fracture_detail
