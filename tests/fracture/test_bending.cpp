// Bending fracture (Metrikin 2014 Sec. 5.5.3, Fig. 25-27): stencil, remnants and wedges of known floes.
#include <catch2/catch.hpp>

#include "fracture/bending.hpp"

#include <cmath>

using namespace icetank;
using V = Eigen::Vector2d;

namespace {
double totalArea(const std::vector<Polygon2>& ps) {
  double a = 0;
  for (const Polygon2& p : ps) a += std::abs(signedArea(p));
  return a;
}
// Area of the part of the regular 2N-gon of circumradius R centred `depth` below a straight edge that lies above
// the edge: half the polygon minus the strip of height depth through its centre (width 2 R there).
double halfStencilArea(int n, double r, double depth) {
  const double full = 0.5 * 2 * n * r * r * std::sin(M_PI / n);
  return 0.5 * full - 2 * r * depth + depth * depth * std::tan(M_PI / (2 * n));
}
}  // namespace

TEST_CASE("the stencil is a regular 2 N-gon rotated by theta_crack around the crack start (Fig. 25)",
          "[fracture][bending]") {
  const Polygon2 s = bendingStencil(V(1, 2), 0.3, 3, 2.0);
  REQUIRE(s.size() == 6);
  for (int i = 0; i < 6; ++i) {
    CHECK((s[i] - V(1, 2)).norm() == Approx(2.0).epsilon(1e-14));
    CHECK(std::remainder(std::atan2(s[i].y() - 2, s[i].x() - 1) - (0.3 + i * M_PI / 3), 2 * M_PI) ==
          Approx(0).margin(1e-14));
  }
  CHECK(signedArea(s) == Approx(1.5 * std::sqrt(3.0) * 4.0).epsilon(1e-14));
  // The wedge triangles tile the stencil.
  double tri = 0;
  for (int i = 0; i < 6; ++i) tri += signedArea(wedgeTriangle(V(1, 2), 0.3, 3, 2.0, i));
  CHECK(tri == Approx(signedArea(s)).epsilon(1e-14));
}

TEST_CASE("a large floe loses a half stencil of N wedges and keeps one remnant (Fig. 26)", "[fracture][bending]") {
  const Polygon2 floe = {{0, 0}, {20, 0}, {20, 20}, {0, 20}};
  const double depth = 1e-4;   // the crack start sits the inset off the edge
  const BendingPieces b = bendPolygon(floe, V(10, -depth), 0.0, 3, 3.0);
  REQUIRE(b.ok);
  REQUIRE(b.remnants.size() == 1);
  CHECK(b.remnants[0].size() == 8);   // 4 corners + 2 edge crossings + 2 stencil vertices inside
  REQUIRE(b.wedges.size() == 3);      // the stencil's other half lies outside the floe
  CHECK(totalArea(b.wedges) == Approx(halfStencilArea(3, 3.0, depth)).epsilon(1e-12));
  // Area is conserved exactly by the exact Booleans (to rounding of the output vertices).
  CHECK(totalArea(b.remnants) + totalArea(b.wedges) == Approx(400.0).epsilon(1e-13));
  for (const Polygon2& w : b.wedges) CHECK(signedArea(w) > 0);
}

TEST_CASE("a small floe breaks into several remnants and the wedges (Fig. 27)", "[fracture][bending]") {
  // 6 x 2 m floe, stencil radius 2.5 m centred on the bottom edge: it spans the floe's height, so two corner
  // remnants stay, one at each end.
  const Polygon2 floe = {{0, 0}, {6, 0}, {6, 2}, {0, 2}};
  const BendingPieces b = bendPolygon(floe, V(3, -1e-4), 0.0, 3, 2.5);
  REQUIRE(b.ok);
  CHECK(b.remnants.size() == 2);
  for (const Polygon2& r : b.remnants) CHECK(r.size() == 4);
  CHECK(b.wedges.size() == 3);
  CHECK(totalArea(b.remnants) + totalArea(b.wedges) == Approx(12.0).epsilon(1e-13));
  // The corner remnant: (5.5, 0)-(6, 0)-(6, 2)-(x, 2) with x on the stencil edge from (5.5, 0) to (4.25, 2.165).
  const double x2 = 5.5 - 1.25 * (2.0 + 1e-4) / (2.5 * std::sin(M_PI / 3));
  const double x0 = 5.5 - 1.25 * 1e-4 / (2.5 * std::sin(M_PI / 3));
  const double corner = 2.0 * (6.0 - 0.5 * (x0 + x2));
  CHECK(std::abs(signedArea(b.remnants[0])) == Approx(corner).epsilon(1e-9));
  CHECK(std::abs(signedArea(b.remnants[1])) == Approx(corner).epsilon(1e-9));
}

TEST_CASE("bending a concave floe yields wedges from disjoint parts of one triangle", "[fracture][bending]") {
  // A "U" loaded below its gap, N = 3, R = 4: the middle triangle (60..120 degrees) meets the bar (y < 1) and,
  // above y = 1.73, both prongs: 3 pieces; the side triangles 1 each. The hexagon covers the whole bar, so
  // the prongs' tops are two remnants.
  const Polygon2 u = {{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 1}, {2, 1}, {2, 6}, {0, 6}};
  const BendingPieces b = bendPolygon(u, V(3, -1e-4), 0.0, 3, 4.0);
  REQUIRE(b.ok);
  CHECK(b.wedges.size() == 5);
  CHECK(b.remnants.size() == 2);
  const double area_u = 36.0 - 10.0;
  CHECK(totalArea(b.remnants) + totalArea(b.wedges) == Approx(area_u).epsilon(1e-13));
}

TEST_CASE("a stencil inside the floe would leave a hole and is refused", "[fracture][bending]") {
  const Polygon2 floe = {{0, 0}, {20, 0}, {20, 20}, {0, 20}};
  CHECK_FALSE(bendPolygon(floe, V(10, 10), 0.0, 3, 2.0).ok);
}
