#include "scenarios/icefield/convex_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace icetank::icefield {

Aabb2 boundsOf(const Eigen::Vector2d* v, int n) {
  Aabb2 b{v[0].x(), v[0].y(), v[0].x(), v[0].y()};
  for (int i = 1; i < n; ++i) {
    b.x_min = std::min(b.x_min, v[i].x());
    b.x_max = std::max(b.x_max, v[i].x());
    b.y_min = std::min(b.y_min, v[i].y());
    b.y_max = std::max(b.y_max, v[i].y());
  }
  return b;
}

namespace {
// True when some edge of `a` separates the polygons. For a counter-clockwise `a` the line through edge
// (p, q) supports `a` with outward normal (q - p) rotated by -90 degrees, so the polygons are apart along it
// when every vertex of `b` lies strictly beyond that line; the first vertex that does not ends the axis.
bool edgeOfASeparates(const Eigen::Vector2d* a, int na, const Eigen::Vector2d* b, int nb) {
  for (int i = 0; i < na; ++i) {
    const Eigen::Vector2d& p = a[i];
    const Eigen::Vector2d& q = a[i + 1 == na ? 0 : i + 1];
    const double nx = q.y() - p.y(), ny = p.x() - q.x();
    const double a_hi = nx * p.x() + ny * p.y();
    bool apart = true;
    for (int k = 0; k < nb; ++k) {
      if (nx * b[k].x() + ny * b[k].y() <= a_hi) {
        apart = false;
        break;
      }
    }
    if (apart) return true;
  }
  return false;
}
}  // namespace

bool convexPolygonsOverlap(const Eigen::Vector2d* a, int na, const Eigen::Vector2d* b, int nb) {
  return !edgeOfASeparates(a, na, b, nb) && !edgeOfASeparates(b, nb, a, na);
}

double signedAreaOf(const Eigen::Vector2d* v, int n) {
  double s = 0;
  const Eigen::Vector2d o = v[0];   // shifted: accurate far from the origin
  for (int i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d u = v[i] - o, w = v[i + 1] - o;
    s += u.x() * w.y() - w.x() * u.y();
  }
  return 0.5 * s;
}

Eigen::Vector2d centroidOf(const Eigen::Vector2d* v, int n) {
  const Eigen::Vector2d o = v[0];
  double a = 0, cx = 0, cy = 0;
  for (int i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d u = v[i] - o, w = v[i + 1] - o;
    const double c = u.x() * w.y() - w.x() * u.y();
    a += c;
    cx += (u.x() + w.x()) * c;
    cy += (u.y() + w.y()) * c;
  }
  if (a == 0) return o;
  return o + Eigen::Vector2d(cx / (3 * a), cy / (3 * a));
}

int clipToHalfPlane(const Eigen::Vector2d* in, int n, const Eigen::Vector2d& normal, double offset,
                    Eigen::Vector2d* out) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = in[i];
    const Eigen::Vector2d& q = in[i + 1 == n ? 0 : i + 1];
    const double dp = normal.dot(p) - offset, dq = normal.dot(q) - offset;
    if (dp <= 0) out[m++] = p;
    if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) out[m++] = p + (dp / (dp - dq)) * (q - p);
  }
  return m;
}

int clipToBox(const Eigen::Vector2d* in, int n, const Aabb2& box, Eigen::Vector2d* out, Eigen::Vector2d* scratch) {
  // Four planes, ping-ponging between the buffers so the result ends in `out`.
  int m = clipToHalfPlane(in, n, Eigen::Vector2d(-1, 0), -box.x_min, out);
  if (m == 0) return 0;
  m = clipToHalfPlane(out, m, Eigen::Vector2d(1, 0), box.x_max, scratch);
  if (m == 0) return 0;
  m = clipToHalfPlane(scratch, m, Eigen::Vector2d(0, -1), -box.y_min, out);
  if (m == 0) return 0;
  m = clipToHalfPlane(out, m, Eigen::Vector2d(0, 1), box.y_max, scratch);
  for (int i = 0; i < m; ++i) out[i] = scratch[i];
  return m;
}

void scaleAbout(Eigen::Vector2d* v, int n, const Eigen::Vector2d& centre, double s) {
  for (int i = 0; i < n; ++i) v[i] = centre + s * (v[i] - centre);
}

namespace {
// Second moments of area about the centroid: sxx = ∫x² dA, syy = ∫y² dA, sxy = ∫xy dA (CCW gives > 0).
void centralMoments(const Eigen::Vector2d* v, int n, double& sxx, double& syy, double& sxy) {
  const Eigen::Vector2d c = centroidOf(v, n);
  sxx = syy = sxy = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d u = v[i] - c, w = v[i + 1 == n ? 0 : i + 1] - c;
    const double cr = u.x() * w.y() - w.x() * u.y();
    sxx += (u.x() * u.x() + u.x() * w.x() + w.x() * w.x()) * cr;
    syy += (u.y() * u.y() + u.y() * w.y() + w.y() * w.y()) * cr;
    sxy += (u.x() * w.y() + 2 * u.x() * u.y() + 2 * w.x() * w.y() + w.x() * u.y()) * cr;
  }
  sxx /= 12;
  syy /= 12;
  sxy /= 24;
}
}  // namespace

double equivalentAspectRatio(const Eigen::Vector2d* v, int n) {
  double sxx, syy, sxy;
  centralMoments(v, n, sxx, syy, sxy);
  const double mean = 0.5 * (sxx + syy);
  const double radius = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
  const double lo = mean - radius, hi = mean + radius;
  if (!(lo > 0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(hi / lo);
}

Eigen::Vector2d principalLongAxis(const Eigen::Vector2d* v, int n) {
  double sxx, syy, sxy;
  centralMoments(v, n, sxx, syy, sxy);
  // Eigenvector of [[sxx, sxy], [sxy, syy]] for the larger eigenvalue (Mohr's circle angle).
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  return Eigen::Vector2d(std::cos(theta), std::sin(theta));
}

std::int64_t FlatPolygons::add(const Eigen::Vector2d* v, int n) {
  vertices_m.insert(vertices_m.end(), v, v + n);
  offset.push_back(static_cast<std::uint32_t>(vertices_m.size()));
  return size() - 1;
}

}  // namespace icetank::icefield
