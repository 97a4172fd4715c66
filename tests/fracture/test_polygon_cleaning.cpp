// Polygon cleaning (Metrikin 2014 Alg. 10, Fig. 28) and the convexity check (Alg. 11).
#include <catch2/catch.hpp>

#include "fracture/detail/crack_geometry.hpp"
#include "kernels/geometry/polygon.hpp"
#include "fracture/detail/polygon_cleaning.hpp"

#include <cmath>

using namespace icetank;
using namespace icetank::fracture_detail;

TEST_CASE("cleaning merges short edges, removes a spike and straightens a smooth corner (Fig. 28)",
          "[fracture][cleaning]") {
  // A 1 m square with: a vertex 2 mm after a corner (short edge, green), a spike on the top edge (red), and a
  // nearly straight vertex on the left edge (blue, a 2 degree bend).
  const Polygon2 p = {{0, 0},   {1, 0},   {1.002, 0.0}, {1, 1},     {0.6, 1},
                      {0.59, 1.5}, {0.58, 1}, {0, 1},       {0.01, 0.5}};
  const CleaningResult r = cleanPolygon(p, 5e-3);
  CHECK_FALSE(r.rolled_back);
  REQUIRE(r.polygon.size() == 4);
  // The corners of the unit square survive (the merged pair keeps the vertex after the short edge).
  double area = std::abs(signedArea(r.polygon));
  CHECK(area == Approx(1.0).epsilon(2e-3));
  CHECK(r.removed_vertices == 5);
  for (const auto& v : r.polygon) {
    const bool corner = (v - Eigen::Vector2d(0, 0)).norm() < 3e-3 || (v - Eigen::Vector2d(1, 0)).norm() < 3e-3 ||
                        (v - Eigen::Vector2d(1, 1)).norm() < 3e-3 || (v - Eigen::Vector2d(0, 1)).norm() < 3e-3;
    CHECK(corner);
  }
}

TEST_CASE("cleaning leaves a clean polygon unchanged", "[fracture][cleaning]") {
  const Polygon2 p = {{0, 0}, {3, 0}, {3, 2}, {1.5, 1}, {0, 2}};
  const CleaningResult r = cleanPolygon(p, 5e-3);
  CHECK(r.removed_vertices == 0);
  CHECK(r.polygon == p);
}

TEST_CASE("cleaning is rolled back when removing a vertex makes the polygon intersect itself",
          "[fracture][cleaning]") {
  // The bottom edge bends by ~7 degrees at (5, -0.3), so Alg. 10 removes that vertex; the straight edge would
  // then cut the notch that comes down to y = -0.1, so the original polygon must come back.
  const Polygon2 p = {{0, 0},  {5, -0.3}, {10, 0},      {10, 2},  {5.2, 2},
                      {5.05, -0.1}, {4.95, -0.1}, {4.8, 2}, {0, 2}};
  REQUIRE_FALSE(hasSelfIntersection(p));
  const CleaningResult r = cleanPolygon(p, 5e-3);
  CHECK(r.rolled_back);
  CHECK(r.polygon == p);
}

TEST_CASE("a sliver cleans down below three vertices", "[fracture][cleaning]") {
  const CleaningResult r = cleanPolygon({{0, 0}, {1, 0}, {0.5, 0.001}}, 5e-3);
  CHECK(r.polygon.size() < 3);
}

TEST_CASE("convexity follows the sign of consecutive edge cross products (Alg. 11)", "[fracture][cleaning]") {
  CHECK(isConvex({{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
  CHECK(isConvex({{0, 0}, {0, 2}, {2, 2}, {2, 0}}));             // clockwise, still convex
  CHECK(isConvex({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}));     // collinear vertex is fine
  CHECK_FALSE(isConvex({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}));   // L-shape
  // The reflex vertex is the one before the last: the paper's loop would miss it.
  CHECK_FALSE(isConvex({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}}));
}
