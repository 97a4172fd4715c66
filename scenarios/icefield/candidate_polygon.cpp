#include "scenarios/icefield/candidate_polygon.hpp"

#include "scenarios/icefield/convex_polygon.hpp"

#include <algorithm>
#include <cmath>

namespace icetank::icefield {

SizeInterval sizeSubInterval(const Eigen::Vector2d& d_min_m, const Eigen::Vector2d& d_max_m, int n_size, int i) {
  const Eigen::Vector2d step = (d_max_m - d_min_m) / static_cast<double>(n_size);
  SizeInterval s;
  s.d_min_m = d_min_m + static_cast<double>(n_size - i) * step;
  s.d_max_m = d_min_m + static_cast<double>(n_size - i + 1) * step;
  return s;
}

SizeInterval correctNarrowness(SizeInterval s, double d_lim) {
  // Algorithm 2. The first two tests are the paper's (y too long against x, for the lower and the upper
  // bound). Its third and fourth lines, as printed, compare d_max,x / d_max,y but correct d_min,x, and
  // d_min,x / d_max,y but correct d_max,x; read as the mirror images of the first two (x too long against
  // y, each bound on its own), which is what "limit every bound's side ratio to d_lim" needs.
  Eigen::Vector2d& lo = s.d_min_m;
  Eigen::Vector2d& hi = s.d_max_m;
  if (lo.y() / lo.x() > d_lim) lo.y() = d_lim * lo.x();
  if (hi.y() / hi.x() > d_lim) hi.y() = d_lim * hi.x();
  if (lo.x() / lo.y() > d_lim) lo.x() = d_lim * lo.y();
  if (hi.x() / hi.y() > d_lim) hi.x() = d_lim * hi.y();
  return s;
}

namespace {
// A point on segment p -> q, uniform in the part that keeps `reserve` free next to both ends. The reserve
// is cut to a quarter of the edge when the edge is shorter than 4 t (late corner cuts of a many-vertex
// polygon), so a point can always be drawn and never lands on a vertex.
Eigen::Vector2d pointOnEdge(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double t, CounterRng& rng) {
  const double len = (q - p).norm();
  const double reserve = std::min(t, 0.25 * len);
  const double s = len > 0 ? rng.uniform(reserve / len, 1.0 - reserve / len) : 0.5;
  return p + s * (q - p);
}
}  // namespace

int randomConvexPolygonInUnitSquare(int n_ver, double t, CounterRng& rng, Eigen::Vector2d* out) {
  // Fig. 13 a-b: one point on each edge of the unit square, t kept free at the corners -> a convex
  // quadrilateral, counter-clockwise (bottom, right, top, left edge).
  const Eigen::Vector2d corner[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int e = 0; e < 4; ++e) out[e] = pointOnEdge(corner[e], corner[(e + 1) % 4], t, rng);
  int m = 4;
  if (n_ver == 3) {
    // Not in the paper (it needs N_ver >= 4): drop one random vertex; three points on three different
    // edges, away from the corners, are never collinear.
    const int k = rng.integer(0, 3);
    for (int i = k; i < 3; ++i) out[i] = out[i + 1];
    return 3;
  }
  // Fig. 13 c-f: replace a random vertex by two new points on its two edges (t kept free at their ends).
  // Cutting a corner of a convex polygon with points inside its edges keeps it strictly convex.
  while (m < n_ver) {
    const int k = rng.integer(0, m - 1);
    const Eigen::Vector2d prev = out[(k + m - 1) % m], cur = out[k], next = out[(k + 1) % m];
    const Eigen::Vector2d a = pointOnEdge(prev, cur, t, rng);
    const Eigen::Vector2d b = pointOnEdge(cur, next, t, rng);
    for (int i = m; i > k + 1; --i) out[i] = out[i - 1];   // open a slot after k
    out[k] = a;
    out[k + 1] = b;
    ++m;
  }
  return m;
}

int makeCandidatePolygon(IceFieldSpec::Shape shape, int n_ver, double t, const Eigen::Vector2d& size_m,
                         CounterRng& rng, Eigen::Vector2d* out) {
  const double dx = size_m.x(), dy = size_m.y();
  if (shape == IceFieldSpec::Shape::Rectangular) {
    out[0] = {-0.5 * dx, -0.5 * dy};
    out[1] = {0.5 * dx, -0.5 * dy};
    out[2] = {0.5 * dx, 0.5 * dy};
    out[3] = {-0.5 * dx, 0.5 * dy};
    return 4;
  }
  const int n = randomConvexPolygonInUnitSquare(n_ver, t, rng, out);
  // Sec. 4.3.2: scale to the bounding box d_cur_min and centre it,
  // r <- r . d_scale - 0.5 d_cur_min - (x_min, y_min) . d_scale ...
  const Aabb2 box = boundsOf(out, n);
  const Eigen::Vector2d scale(dx / box.width(), dy / box.height());
  for (int i = 0; i < n; ++i)
    out[i] = Eigen::Vector2d((out[i].x() - box.x_min) * scale.x() - 0.5 * dx,
                             (out[i].y() - box.y_min) * scale.y() - 0.5 * dy);
  // ... then r <- r sqrt(d_x d_y / A_polygon): the polygon gets the area of the d_cur_min rectangle.
  const double area = signedAreaOf(out, n);
  const double s = std::sqrt(dx * dy / area);
  for (int i = 0; i < n; ++i) out[i] *= s;
  return n;
}

}  // namespace icetank::icefield
