#include "fracture/detail/crack_geometry.hpp"

#include "kernels/math/constants.hpp"

#include <algorithm>
#include <cmath>

namespace icetank::fracture_detail {

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double v = cross(b - a, c - a);
  const double scale = (b - a).norm() * (c - a).norm();
  if (std::abs(v) <= 1e-14 * scale) return 0;
  return v > 0 ? 1 : -1;
}
bool onSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}
}  // namespace

Eigen::Vector2d closestPointOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& r1, const Eigen::Vector2d& r2) {
  const Eigen::Vector2d d = r2 - r1;
  const double d2 = d.squaredNorm();
  if (d2 < 1e-12) return r1;
  const double t = std::clamp(d.dot(p - r1) / d2, 0.0, 1.0);
  return r1 + t * d;
}

BoundaryPoint closestBoundaryPoint(const Polygon2& poly, const Eigen::Vector2d& p) {
  BoundaryPoint best;
  best.distance_m = 1e300;
  const int n = static_cast<int>(poly.size());
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d c = closestPointOnSegment(p, poly[static_cast<std::size_t>(k)],
                                                    poly[static_cast<std::size_t>((k + 1) % n)]);
    const double dist = (c - p).norm();
    if (dist < best.distance_m) {
      best.distance_m = dist;
      best.point_m = c;
      best.edge = k;
    }
  }
  return best;
}

double crackAngle_rad(const Eigen::Vector2d& n_break) {
  double theta = std::atan2(n_break.y(), n_break.x());
  if (theta < 0) theta += 2.0 * kPi;
  return theta - 0.5 * kPi;
}

bool lineEdgeIntersection(const Eigen::Vector2d& s, const Eigen::Vector2d& d, const Eigen::Vector2d& r1,
                          const Eigen::Vector2d& r2, LineHit& hit) {
  // Solve s + u d = r1 + t (r2 - r1): crossing with d gives t = ((s - r1) x d) / ((r2 - r1) x d); the
  // denominator is the paper's delta (Alg. 8).
  const Eigen::Vector2d e = r2 - r1;
  const double delta = cross(e, d);
  if (std::abs(delta) < 1e-8) return false;
  double t = cross(s - r1, d) / delta;
  if (t < -1e-8 || t > 1.0 + 1e-8) return false;
  t = std::clamp(t, 0.0, 1.0);
  hit.edge_t = t;
  hit.point_m = t == 1.0 ? r2 : Eigen::Vector2d(r1 + t * e);
  hit.ray_u_m = (hit.point_m - s).dot(d);
  return true;
}

bool segmentsIntersect(const Eigen::Vector2d& a1, const Eigen::Vector2d& a2, const Eigen::Vector2d& b1,
                       const Eigen::Vector2d& b2) {
  const int o1 = orientation(a1, a2, b1), o2 = orientation(a1, a2, b2);
  const int o3 = orientation(b1, b2, a1), o4 = orientation(b1, b2, a2);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && onSegment(a1, a2, b1)) return true;
  if (o2 == 0 && onSegment(a1, a2, b2)) return true;
  if (o3 == 0 && onSegment(b1, b2, a1)) return true;
  if (o4 == 0 && onSegment(b1, b2, a2)) return true;
  return false;
}

bool hasSelfIntersection(const Polygon2& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return true;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a1 = poly[i];
    const Eigen::Vector2d& a2 = poly[(i + 1) % n];
    if ((a2 - a1).squaredNorm() == 0.0) return true;   // repeated vertex: degenerate edge
    for (std::size_t j = i + 1; j < n; ++j) {
      const Eigen::Vector2d& b1 = poly[j];
      const Eigen::Vector2d& b2 = poly[(j + 1) % n];
      const bool next = j == i + 1;
      const bool prev = i == 0 && j == n - 1;
      if (next || prev) {
        // Adjacent edges share one vertex; they intersect improperly only when they fold back onto each
        // other (collinear and overlapping).
        const Eigen::Vector2d& shared = next ? a2 : a1;
        const Eigen::Vector2d& other_a = next ? a1 : a2;
        const Eigen::Vector2d& other_b = next ? b2 : b1;
        if (orientation(other_a, shared, other_b) == 0 && (other_a - shared).dot(other_b - shared) > 0) return true;
        continue;
      }
      if (segmentsIntersect(a1, a2, b1, b2)) return true;
    }
  }
  return false;
}

bool pointInPolygon(const Polygon2& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

Eigen::Vector2d orientedBoundingBox_m(const Polygon2& poly) {
  const std::size_t n = poly.size();
  double best_area = 1e300;
  Eigen::Vector2d best(0, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& rj = poly[(i + n - 1) % n];
    const Eigen::Vector2d edge = poly[i] - rj;
    const double len = edge.norm();
    if (len <= 0) continue;
    const Eigen::Vector2d x_axis = edge / len;
    const Eigen::Vector2d y_axis(-x_axis.y(), x_axis.x());
    double min_x = 0, max_x = 0, min_y = 0, max_y = 0;
    for (const Eigen::Vector2d& rk : poly) {
      const Eigen::Vector2d d = rk - rj;
      const double xp = d.dot(x_axis), yp = d.dot(y_axis);
      min_x = std::min(min_x, xp);
      max_x = std::max(max_x, xp);
      min_y = std::min(min_y, yp);
      max_y = std::max(max_y, yp);
    }
    const double area = (max_x - min_x) * (max_y - min_y);
    if (area < best_area) {
      best_area = area;
      best = Eigen::Vector2d(max_x - min_x, max_y - min_y);
    }
  }
  return best;
}

Polygon2 removeNearDuplicates(const Polygon2& poly, double tol) {
  Polygon2 out;
  out.reserve(poly.size());
  for (const Eigen::Vector2d& v : poly)
    if (out.empty() || (v - out.back()).norm() >= tol) out.push_back(v);
  while (out.size() > 1 && (out.front() - out.back()).norm() < tol) out.pop_back();
  return out;
}

}  // namespace icetank::fracture_detail
