// Generation of broken floes (Metrikin 2014 Sec. 5.5.4): cleaning, flake removal, convex decomposition of
// concave pieces, and the children's state.
#include <catch2/catch.hpp>

#include "fracture/detail/cgal_polygons.hpp"
#include "kernels/geometry/polygon.hpp"
#include "fracture/detail/polygon_cleaning.hpp"
#include "fracture/new_floes.hpp"

#include <cmath>

using namespace icetank;
using V = Eigen::Vector2d;

namespace {
double totalArea(const std::vector<Polygon2>& ps) {
  double a = 0;
  for (const Polygon2& p : ps) a += std::abs(signedArea(p));
  return a;
}
bool isOriginalVertex(const Polygon2& poly, const V& v) {
  for (const V& q : poly)
    if ((q - v).norm() < 1e-12) return true;
  return false;
}
// A star with `n` spikes, outer radius 3, inner 1.5: concave with 2 n vertices.
Polygon2 star(int n) {
  Polygon2 p;
  for (int i = 0; i < 2 * n; ++i) {
    const double r = i % 2 ? 1.5 : 3.0, a = i * M_PI / n;
    p.emplace_back(r * std::cos(a) + 10, r * std::sin(a) - 4);
  }
  return p;
}
}  // namespace

TEST_CASE("an L-shaped piece is decomposed into convex pieces whose areas sum to it", "[fracture][new_floes]") {
  const Polygon2 l_shape = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};
  const auto parts = fracture_detail::convexPartition(l_shape);
  CHECK(parts.size() == 2);   // the optimal partition of an L
  for (const Polygon2& p : parts) {
    CHECK(isConvex(p));
    CHECK(signedArea(p) > 0);
    for (const V& v : p) CHECK(isOriginalVertex(l_shape, v));   // no Steiner points
  }
  CHECK(totalArea(parts) == Approx(6.0).epsilon(1e-14));
}

TEST_CASE("a many-vertex concave piece takes the approximate partition and still sums to its area",
          "[fracture][new_floes]") {
  const Polygon2 s = star(16);   // 32 vertices: above the optimal-partition limit
  REQUIRE(s.size() > fracture_detail::kOptimalPartitionMaxVertices);
  const auto parts = fracture_detail::convexPartition(s);
  CHECK(parts.size() >= 16);
  for (const Polygon2& p : parts) CHECK(isConvex(p));
  CHECK(totalArea(parts) == Approx(std::abs(signedArea(s))).epsilon(1e-12));
  // A convex polygon is its own one piece.
  CHECK(fracture_detail::convexPartition({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).size() == 1);
}

TEST_CASE("finishing pieces deletes flakes and keeps the area book-keeping exact", "[fracture][new_floes]") {
  const FractureThresholds t = scaledThresholds(1.0);
  const std::vector<Polygon2> raw = {
      {{0, 0}, {2, 0}, {2, 2}, {0, 2}},                         // kept as is
      {{5, 5}, {5.01, 5}, {5.01, 5.01}, {5, 5.01}},             // 1e-4 m^2: a flake
      {{10, 0}, {12, 0}, {12.003, 0.0}, {12, 1}, {10, 1}},      // 3 mm edge cleaned away
      {{20, 0}, {24, 0}, {24, 1}, {21, 1}, {21, 3}, {20, 3}}};  // concave: gets convex pieces
  const FinishedPieces f = finishPieces(raw, t);
  REQUIRE(f.polygons.size() == 3);
  CHECK(f.flakes_deleted == 1);
  CHECK(f.polygons[1].size() == 4);
  CHECK(f.convex_pieces[0].empty());
  CHECK(f.convex_pieces[1].empty());
  REQUIRE(f.convex_pieces[2].size() == 2);
  CHECK(totalArea(f.convex_pieces[2]) == Approx(6.0).epsilon(1e-14));
  CHECK(f.raw_area_m2 == Approx(totalArea(raw)).epsilon(1e-14));
  CHECK(f.kept_area_m2 + f.discarded_area_m2 == Approx(f.raw_area_m2).epsilon(1e-14));
  CHECK(f.kept_area_m2 == Approx(totalArea(f.polygons)).epsilon(1e-14));
  for (const Polygon2& p : f.polygons) CHECK(std::abs(signedArea(p)) >= t.flake_area_m2);
}

TEST_CASE("a child moves with the parent's rigid-body velocity at its centroid", "[fracture][new_floes]") {
  ParentState parent;
  parent.id = 42;
  parent.generation = 2;
  parent.flags = kFloeBreakable | kFloeFromLevelIce;
  parent.thickness_m = 0.5;
  parent.density_kgpm3 = 910;
  parent.sigma_f_Pa = 4e5;
  parent.material = 1;
  parent.center_of_mass_m = Eigen::Vector3d(1, 1, -0.2);
  parent.velocity_mps = Eigen::Vector3d(0.5, -0.1, 0);
  parent.angular_velocity_radps = Eigen::Vector3d(0, 0, 0.2);
  const Polygon2 piece = {{3, 1}, {5, 1}, {5, 3}, {3, 3}};   // centroid (4, 2)
  const FloeSpec s = childFloeSpec(piece, {}, parent, 20.0);
  // v = v_old + Omega x (r_new - r_old) = (0.5, -0.1, 0) + 0.2 z x (3, 1, 0) = (0.5 - 0.2, -0.1 + 0.6, 0).
  CHECK(s.velocity_mps.x() == Approx(0.3).epsilon(1e-14));
  CHECK(s.velocity_mps.y() == Approx(0.5).epsilon(1e-14));
  CHECK(s.velocity_mps.z() == 0.0);
  CHECK(s.angular_velocity_radps == parent.angular_velocity_radps);
  CHECK(s.center_z_m == -0.2);
  CHECK(s.parent_id == 42);
  CHECK(s.generation == 3);
  CHECK(s.thickness_m == 0.5);
  CHECK(s.density_kgpm3 == 910);
  CHECK(s.sigma_f_Pa == 4e5);
  CHECK(s.material == 1);
  // 4 m^2 <= 20 h^2 = 5 m^2: not breakable; the level-ice origin is inherited.
  CHECK(s.flags == kFloeFromLevelIce);
  CHECK((childFloeSpec(piece, {}, parent, 10.0).flags & kFloeBreakable) != 0);   // 4 > 10 * 0.25
}
