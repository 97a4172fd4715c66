#include "fracture/splitting.hpp"

#include "fracture/detail/crack_geometry.hpp"
#include "kernels/math/constants.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace icetank {

namespace fd = fracture_detail;

namespace {

// The crack of one ray direction, or found = false.
SplitCrack crackAlong(const Polygon2& poly, const Eigen::Vector2d& s, double angle, double guard,
                      std::vector<fd::LineHit>& hits) {
  SplitCrack c;
  c.direction_rad = angle;
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  const int n = static_cast<int>(poly.size());
  hits.clear();
  for (int k = 0; k < n; ++k) {
    fd::LineHit h;
    if (!fd::lineEdgeIntersection(s, d, poly[static_cast<std::size_t>(k)], poly[static_cast<std::size_t>((k + 1) % n)], h))
      continue;
    h.edge = k;
    // Vertex guard (Sec. 5.5.2): a line through a vertex hits both edges there; keep the first.
    bool duplicate = false;
    for (const fd::LineHit& o : hits) duplicate = duplicate || (o.point_m - h.point_m).norm() < guard;
    if (!duplicate) hits.push_back(h);
  }
  if (hits.size() < 2) return c;
  // The hit nearest to the crack start becomes the start (ties: lowest edge index, as hits are in edge order).
  std::size_t i_start = 0;
  for (std::size_t i = 1; i < hits.size(); ++i)
    if (std::abs(hits[i].ray_u_m) < std::abs(hits[i_start].ray_u_m)) i_start = i;
  const fd::LineHit start = hits[i_start];
  // End: the smallest positive p = (r - start) . n_split, i.e. where the crack first leaves the ice.
  double best_p = 1e300;
  int i_end = -1;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (i == i_start) continue;
    const double p = (hits[i].point_m - start.point_m).dot(d);
    if (p > guard && p < best_p) {
      best_p = p;
      i_end = static_cast<int>(i);
    }
  }
  if (i_end < 0) return c;
  const fd::LineHit& end = hits[static_cast<std::size_t>(i_end)];
  if (end.edge == start.edge) return c;
  // No edge lies between start and end along the ray, so the crack is wholly inside or wholly outside the
  // ice; its midpoint tells which (rays pointing out of the floe, Fig. 21, are skipped here).
  if (!fd::pointInPolygon(poly, 0.5 * (start.point_m + end.point_m))) return c;
  c.found = true;
  c.start_m = start.point_m;
  c.end_m = end.point_m;
  c.start_edge = start.edge;
  c.end_edge = end.edge;
  c.length_m = best_p;
  return c;
}
}  // namespace

SplitCrack shortestSplitCrack(const Polygon2& poly, const Eigen::Vector2d& s, double theta, int n_wedges, double guard) {
  SplitCrack best;
  std::vector<fd::LineHit> hits;
  hits.reserve(poly.size());
  const double step = kPi / static_cast<double>(n_wedges);
  for (int i = 0; i <= n_wedges; ++i) {
    const SplitCrack c = crackAlong(poly, s, theta + i * step, guard, hits);
    if (c.found && (!best.found || c.length_m < best.length_m)) best = c;
  }
  return best;
}

std::array<Polygon2, 2> splitAlongCrack(const Polygon2& poly, const SplitCrack& c, double guard) {
  const std::size_t n = poly.size();
  const std::size_t s = static_cast<std::size_t>(c.start_edge), e = static_cast<std::size_t>(c.end_edge);
  std::array<Polygon2, 2> out;
  // First: start, vertices start_edge+1 .. end_edge, end.
  out[0].push_back(c.start_m);
  for (std::size_t k = (s + 1) % n;; k = (k + 1) % n) {
    out[0].push_back(poly[k]);
    if (k == e) break;
  }
  out[0].push_back(c.end_m);
  // Second: end, vertices end_edge+1 .. start_edge, start.
  out[1].push_back(c.end_m);
  for (std::size_t k = (e + 1) % n;; k = (k + 1) % n) {
    out[1].push_back(poly[k]);
    if (k == s) break;
  }
  out[1].push_back(c.start_m);
  // A crack end on a vertex repeats it; drop the copy.
  for (Polygon2& p : out) p = fd::removeNearDuplicates(p, guard);
  return out;
}

SplitResult trySplit(const Polygon2& poly, const CrackInitiation& ci, double sk, double r_size,
                     const FractureThresholds& t) {
  SplitResult r;
  r.crack = shortestSplitCrack(poly, ci.crack_start_m, ci.crack_angle_rad, ci.n_wedges, t.vertex_guard_m);
  if (!r.crack.found) return r;
  // Sec. 5.5.2, Fig. 23: a crack shorter than the circumferential crack radius would be overtaken by bending;
  // one longer than S_k R_bending cannot run that far.
  if (r.crack.length_m <= ci.bending_radius_m) { r.outcome = SplitOutcome::TooShort; return r; }
  if (r.crack.length_m >= sk * ci.bending_radius_m) { r.outcome = SplitOutcome::TooLong; return r; }
  const std::array<Polygon2, 2> halves = splitAlongCrack(poly, r.crack, t.vertex_guard_m);
  for (const Polygon2& h : halves)
    if (h.size() < 3 || fd::hasSelfIntersection(h)) { r.outcome = SplitOutcome::SelfIntersection; return r; }
  for (const Polygon2& h : halves)
    if (std::abs(signedArea(h)) < t.flake_area_m2) { r.outcome = SplitOutcome::Flake; return r; }
  for (const Polygon2& h : halves) {
    const Eigen::Vector2d box = fd::orientedBoundingBox_m(h);
    const double lo = std::min(box.x(), box.y()), hi = std::max(box.x(), box.y());
    if (lo <= 0 || hi / lo > r_size) { r.outcome = SplitOutcome::Narrow; return r; }
  }
  r.outcome = SplitOutcome::Split;
  r.pieces = halves;
  return r;
}

}  // namespace icetank
