// Convex collision pieces: hull, convexity test, coplanar-facet merging (io/detail/convex_piece.hpp).
#include "io/detail/convex_piece.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <sstream>

namespace icetank::detail {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Hull = CGAL::Surface_mesh<Point>;

Eigen::Vector3d toEigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

std::string metres(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v << " m";
  return s.str();
}

struct Plane {
  Eigen::Vector3d n;
  double d;
  double distance(const Eigen::Vector3d& p) const { return n.dot(p) - d; }
};

// How far a point lies inside the hull (>= 0 inside; the largest signed plane distance, negated).
double depthInside(const std::vector<Plane>& planes, const Eigen::Vector3d& p) {
  double outside = -1e300;
  for (const auto& pl : planes) outside = std::max(outside, pl.distance(p));
  return -outside;
}

}  // namespace

PieceProblem buildConvexPiece(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              const std::vector<std::uint32_t>& vertex_number,
                              const std::vector<std::uint32_t>& face_number, const std::string& name,
                              ConvexPolyhedron& out) {
  const std::string element = "piece '" + name + "'";
  // Affine extent: the farthest point from p0, then from the line, then from the plane. A tolerance of 1e-6
  // of the piece size absorbs the rounding of OBJ exporters that print six decimals.
  Eigen::Vector3d lo = points.empty() ? Eigen::Vector3d::Zero() : points[0], hi = lo;
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double size = (hi - lo).norm(), tol = 1e-6 * size;
  const auto farthest = [&](auto&& dist) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
      if (dist(points[i]) > dist(points[best])) best = i;
    return best;
  };
  bool solid = points.size() >= 4 && size > 0;
  if (solid) {
    const Eigen::Vector3d p0 = points[0];
    const Eigen::Vector3d p1 = points[farthest([&](const Eigen::Vector3d& p) { return (p - p0).norm(); })];
    const Eigen::Vector3d u = (p1 - p0).normalized();
    const auto line_dist = [&](const Eigen::Vector3d& p) { return (p - p0 - u * u.dot(p - p0)).norm(); };
    const Eigen::Vector3d p2 = points[farthest(line_dist)];
    const Eigen::Vector3d n = u.cross(p2 - p0).normalized();
    const auto plane_dist = [&](const Eigen::Vector3d& p) { return std::abs(n.dot(p - p0)); };
    solid = line_dist(p2) > tol && plane_dist(points[farthest(plane_dist)]) > tol;
  }
  if (!solid)
    return {element, "is flat or has fewer than 4 distinct vertices (" + std::to_string(points.size()) +
                         "); expected a solid convex piece"};

  std::vector<Point> cloud;
  for (const auto& p : points) cloud.emplace_back(p.x(), p.y(), p.z());
  Hull hull;
  CGAL::convex_hull_3(cloud.begin(), cloud.end(), hull);

  // Hull triangles and their planes (outward: CGAL orients hull faces counter-clockwise from outside).
  std::vector<Hull::Face_index> faces(hull.faces().begin(), hull.faces().end());
  std::map<Hull::Face_index, std::size_t> face_slot;
  std::vector<Plane> planes;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    face_slot[faces[i]] = i;
    std::vector<Eigen::Vector3d> c;
    for (auto v : CGAL::vertices_around_face(hull.halfedge(faces[i]), hull)) c.push_back(toEigen(hull.point(v)));
    const Eigen::Vector3d n = (c[1] - c[0]).cross(c[2] - c[0]).normalized();
    planes.push_back({n, n.dot(c[0])});
  }

  // A convex piece is its own hull: no vertex and no face centroid may lie inside it.
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double depth = depthInside(planes, points[i]);
    if (depth > tol)
      return {element, "vertex " + std::to_string(vertex_number[i]) + " lies " + metres(depth) +
                           " inside the convex hull of the piece: the piece is not convex; expected one convex "
                           "piece per OBJ object/group (split it into convex parts)"};
  }
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const Eigen::Vector3d c = (points[triangles[f][0]] + points[triangles[f][1]] + points[triangles[f][2]]) / 3.0;
    const double depth = depthInside(planes, c);
    if (depth > tol)
      return {element, "face " + std::to_string(face_number[f]) + " passes " + metres(depth) +
                           " inside the convex hull of the piece: the piece is not convex; expected one convex "
                           "piece per OBJ object/group (split it into convex parts)"};
  }

  // Merge coplanar hull triangles: grow each group from a seed over shared edges while the neighbour's
  // corners stay within tol of the seed's plane (against the seed, so a finely faceted cylinder does not
  // creep into one face).
  std::vector<int> group(faces.size(), -1);
  int groups = 0;
  for (std::size_t seed = 0; seed < faces.size(); ++seed) {
    if (group[seed] >= 0) continue;
    group[seed] = groups;
    std::deque<std::size_t> queue{seed};
    while (!queue.empty()) {
      const std::size_t f = queue.front();
      queue.pop_front();
      for (auto h : CGAL::halfedges_around_face(hull.halfedge(faces[f]), hull)) {
        const auto g_face = hull.face(hull.opposite(h));
        if (g_face == Hull::null_face()) continue;
        const std::size_t g = face_slot[g_face];
        if (group[g] >= 0) continue;
        bool coplanar = planes[g].n.dot(planes[seed].n) > 0;
        for (auto v : CGAL::vertices_around_face(hull.halfedge(g_face), hull))
          coplanar = coplanar && std::abs(planes[seed].distance(toEigen(hull.point(v)))) <= tol;
        if (coplanar) group[g] = groups, queue.push_back(g);
      }
    }
    ++groups;
  }
  // Each group's boundary half-edges form its outline, counter-clockwise from outside.
  std::map<Hull::Vertex_index, std::uint32_t> vertex_slot;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<std::uint32_t>> polygons;
  for (int g = 0; g < groups; ++g) {
    std::map<Hull::Vertex_index, Hull::Vertex_index> next;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (group[f] != g) continue;
      for (auto h : CGAL::halfedges_around_face(hull.halfedge(faces[f]), hull)) {
        const auto other = hull.face(hull.opposite(h));
        if (other != Hull::null_face() && group[face_slot[other]] == g) continue;
        next[hull.source(h)] = hull.target(h);
      }
    }
    std::vector<std::uint32_t> loop;
    auto v = next.begin()->first;
    for (std::size_t guard = 0; guard <= next.size(); ++guard) {
      auto [it, inserted] = vertex_slot.emplace(v, static_cast<std::uint32_t>(vertices.size()));
      if (inserted) vertices.push_back(toEigen(hull.point(v)));
      loop.push_back(it->second);
      v = next[v];
      if (v == next.begin()->first) break;
    }
    polygons.push_back(std::move(loop));
  }
  out = makeConvexPolyhedron(std::move(vertices), polygons, name);
  return {element, ""};
}

}  // namespace icetank::detail
