// Crack geometry helpers (Metrikin 2014 Alg. 6-9) against hand-computed cases and brute force.
#include <catch2/catch.hpp>

#include "fracture/detail/crack_geometry.hpp"

#include <Eigen/Geometry>

#include <cmath>

using namespace icetank;
using namespace icetank::fracture_detail;
using V = Eigen::Vector2d;

TEST_CASE("the closest point on a segment is the clamped projection (Alg. 6)", "[fracture][geometry]") {
  CHECK((closestPointOnSegment(V(0.3, 2), V(0, 0), V(1, 0)) - V(0.3, 0)).norm() == 0.0);
  CHECK((closestPointOnSegment(V(-2, 1), V(0, 0), V(1, 0)) - V(0, 0)).norm() == 0.0);
  CHECK((closestPointOnSegment(V(5, -1), V(0, 0), V(1, 0)) - V(1, 0)).norm() == 0.0);
  CHECK((closestPointOnSegment(V(5, -1), V(2, 2), V(2, 2)) - V(2, 2)).norm() == 0.0);   // degenerate edge
}

TEST_CASE("the closest boundary point of a polygon matches a brute-force sampling", "[fracture][geometry]") {
  const Polygon2 square = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const BoundaryPoint bp = closestBoundaryPoint(square, V(3.5, 1.0));
  CHECK(bp.edge == 1);
  CHECK((bp.point_m - V(4, 1)).norm() < 1e-15);
  // Brute force: sample every edge finely.
  double best = 1e300;
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s <= 4000; ++s) {
      const V q = square[k] + (square[(k + 1) % 4] - square[k]) * (s / 4000.0);
      best = std::min(best, (q - V(3.5, 1.0)).norm());
    }
  CHECK(bp.distance_m == Approx(best).margin(1e-12));
}

TEST_CASE("the crack angle is the polar angle of n_break in [0, 2 pi) minus pi / 2 (Alg. 7)", "[fracture][geometry]") {
  CHECK(crackAngle_rad(V(1, 0)) == Approx(-M_PI / 2).margin(1e-15));
  CHECK(crackAngle_rad(V(0, 1)) == Approx(0).margin(1e-15));
  CHECK(crackAngle_rad(V(0, -1)) == Approx(M_PI).margin(1e-15));   // atan2 = -pi/2 -> 3 pi / 2 -> pi
  CHECK(crackAngle_rad(V(-1, -1e-12)) == Approx(M_PI / 2).margin(1e-11));
}

TEST_CASE("a line meets an edge where both parametrisations agree (Alg. 8)", "[fracture][geometry]") {
  LineHit h;
  REQUIRE(lineEdgeIntersection(V(0, 0), V(1, 1).normalized(), V(2, 0), V(0, 2), h));
  CHECK((h.point_m - V(1, 1)).norm() < 1e-15);
  CHECK(h.edge_t == Approx(0.5).epsilon(1e-15));
  CHECK(h.ray_u_m == Approx(std::sqrt(2.0)).epsilon(1e-15));
  // Behind the start: negative ray parameter.
  REQUIRE(lineEdgeIntersection(V(3, 3), V(1, 1).normalized(), V(2, 0), V(0, 2), h));
  CHECK(h.ray_u_m == Approx(-2 * std::sqrt(2.0)).epsilon(1e-14));
  // Parallel and missing edges give no hit; a hit within 1e-8 of an end is clamped onto the vertex.
  CHECK_FALSE(lineEdgeIntersection(V(0, 0), V(1, 0), V(0, 1), V(3, 1), h));
  CHECK_FALSE(lineEdgeIntersection(V(0, 0), V(0, 1), V(1, 1), V(3, 1), h));
  REQUIRE(lineEdgeIntersection(V(1 - 1e-9, 0), V(0, 1), V(1, 1), V(3, 1), h));
  CHECK(h.edge_t == 0.0);
  CHECK(h.point_m == V(1, 1));
}

TEST_CASE("self-intersections are found in a bow-tie and not in simple polygons", "[fracture][geometry]") {
  CHECK(hasSelfIntersection({{0, 0}, {2, 2}, {2, 0}, {0, 2}}));
  CHECK_FALSE(hasSelfIntersection({{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
  CHECK_FALSE(hasSelfIntersection({{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}}));   // concave, simple
  CHECK(hasSelfIntersection({{0, 0}, {4, 0}, {2, 0}, {2, 3}}));                 // edge folds back on itself
  CHECK(hasSelfIntersection({{0, 0}, {4, 0}, {4, 4}, {4, 0}, {0, 4}}));         // repeated vertex path
}

TEST_CASE("the oriented bounding box of a rotated rectangle is the rectangle (Alg. 9)", "[fracture][geometry]") {
  Polygon2 r;
  for (const V& v : {V(0, 0), V(6, 0), V(6, 1.5), V(0, 1.5)}) r.push_back(Eigen::Rotation2Dd(0.4) * v + V(3, -2));
  const V box = orientedBoundingBox_m(r);
  CHECK(std::max(box.x(), box.y()) == Approx(6).epsilon(1e-13));
  CHECK(std::min(box.x(), box.y()) == Approx(1.5).epsilon(1e-13));
  // A right triangle: the smallest edge-aligned box is along a leg, legs 3 and 4 -> area 12.
  const V tri = orientedBoundingBox_m({{0, 0}, {4, 0}, {0, 3}});
  CHECK(tri.x() * tri.y() == Approx(12).epsilon(1e-13));
}

TEST_CASE("the point-in-polygon test agrees with the winding of a concave polygon", "[fracture][geometry]") {
  const Polygon2 u = {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  CHECK(pointInPolygon(u, V(0.5, 2)));
  CHECK(pointInPolygon(u, V(2.5, 2)));
  CHECK_FALSE(pointInPolygon(u, V(1.5, 2)));
  CHECK_FALSE(pointInPolygon(u, V(4, 1)));
}
