// Separating-axis test: depth and normal against the exact Minkowski-difference oracle (CGAL hull of A - B)
// on random convex pairs, plus the named cases of Metrikin Sec. 5.1: touching, face-face, edge-edge, deep.
#include <catch2/catch.hpp>

#include "collision/detail/manifold.hpp"
#include "collision/detail/sat.hpp"
#include "collision_test_shapes.hpp"

using namespace icetank;
using namespace icetank::collision_detail;
using namespace icetank::collision_test;

namespace {

OwnedShape randomPiece(CounterRng& rng, int kind, const Eigen::Vector3d& at) {
  const Eigen::Matrix3d R = randomRotation(rng, kind == 0 ? 0.0 : 1.2);
  if (kind <= 1) return prismShape(randomConvexPolygon(rng, rng.integer(3, 10), rng.uniform(1, 4)), rng.uniform(0.3, 2), R, at);
  if (kind == 2) return boxShape(Eigen::Vector3d(rng.uniform(0.5, 3), rng.uniform(0.5, 3), rng.uniform(0.5, 3)), R, at);
  return randomHullShape(rng, rng.integer(6, 16), rng.uniform(1, 3), R, at);
}

// Checks one SAT answer against the oracle; returns true when the case was decisive (not near touching).
bool agreesWithOracle(const OwnedShape& A, const OwnedShape& B) {
  const PenetrationOracle o = minkowskiOracle(A, B);
  const SatResult r = satQuery(A.view(), B.view(), nullptr, true);
  if (std::abs(o.depth_m) < 1e-6) return false;   // too close to touching to call either way
  REQUIRE(r.separated == !o.overlapping);
  if (!o.overlapping) return true;
  CHECK(r.depth_m == Approx(o.depth_m).margin(2e-7));
  // The SAT normal is a minimising direction of the support overlap (exact, from the vertex lists)...
  CHECK(supportOverlap(A, B, r.normal) == Approx(o.depth_m).margin(2e-7));
  // ... and the oracle's when that one is unique.
  if (o.second_depth_m > o.depth_m + 1e-5) CHECK((r.normal - o.normal).norm() < 1e-6);
  // Manifold: witness points on the two surfaces, depth = (point_a - point_b) . n, none deeper than the SAT.
  Manifold m;
  buildManifold(A.view(), B.view(), r, m);
  REQUIRE(m.count >= 1);
  REQUIRE(m.count <= 4);
  for (int k = 0; k < m.count; ++k) {
    const ManifoldPoint& p = m.points[k];
    CHECK(std::abs(surfaceDistance(A, p.point_a_m)) < 1e-8);
    CHECK(std::abs(surfaceDistance(B, p.point_b_m)) < 1e-8);
    CHECK((p.point_a_m - p.point_b_m).dot(m.normal) == Approx(p.depth_m).margin(1e-9));
    CHECK(p.depth_m <= r.depth_m + 1e-8);
    CHECK(p.depth_m >= -kContactBreaking_m);
  }
  return true;
}

}  // namespace

TEST_CASE("SAT depth and normal equal the Minkowski-difference oracle on random convex pairs", "[collision][sat]") {
  int decisive = 0, overlapping = 0;
  for (std::uint64_t trial = 0; trial < 400; ++trial) {
    CounterRng rng(42, RandomStream::IceField, 7, trial);
    const int ka = static_cast<int>(trial % 4), kb = static_cast<int>((trial / 4) % 4);
    const OwnedShape A = randomPiece(rng, ka, Eigen::Vector3d::Zero());
    const Eigen::Vector3d off(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-1.5, 1.5));
    const OwnedShape B = randomPiece(rng, kb, off);
    INFO("trial " << trial << " kinds " << ka << "," << kb);
    if (agreesWithOracle(A, B)) {
      ++decisive;
      overlapping += minkowskiOracle(A, B).overlapping ? 1 : 0;
    }
  }
  CHECK(decisive > 380);
  CHECK(overlapping > 100);   // both outcomes well represented
  CHECK(decisive - overlapping > 50);
}

TEST_CASE("boxes that just touch report a contact of depth zero", "[collision][sat]") {
  const OwnedShape A = boxShape({1, 1, 0.5}, Eigen::Matrix3d::Identity(), {0, 0, -0.5});
  const OwnedShape B = boxShape({0.5, 0.5, 0.5}, Eigen::Matrix3d::Identity(), {0.3, 0.2, 0.5});
  const SatResult r = satQuery(A.view(), B.view(), nullptr, true);
  REQUIRE_FALSE(r.separated);
  CHECK(r.depth_m == Approx(0).margin(1e-12));
  CHECK((r.normal - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
  Manifold m;
  buildManifold(A.view(), B.view(), r, m);
  CHECK(m.count == 4);
  // Lifted by 1e-9 m (beyond the 1e-10 m contact breaking threshold) they separate.
  const OwnedShape B2 = boxShape({0.5, 0.5, 0.5}, Eigen::Matrix3d::Identity(), {0.3, 0.2, 0.5 + 1e-9});
  CHECK(satQuery(A.view(), B2.view(), nullptr, true).separated);
}

TEST_CASE("face-face penetration of two prisms gives the vertical overlap", "[collision][sat]") {
  CounterRng rng(3, RandomStream::IceField, 0, 0);
  const Polygon2 poly = randomConvexPolygon(rng, 8, 3);
  const OwnedShape A = prismShape(poly, 1.0, Eigen::Matrix3d::Identity(), {0, 0, 0});
  const OwnedShape B = prismShape(poly, 1.0, Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix(), {0.1, 0, 0.95});
  const SatResult r = satQuery(A.view(), B.view(), nullptr, true);
  REQUIRE_FALSE(r.separated);
  CHECK(r.depth_m == Approx(0.05).epsilon(1e-12));
  CHECK((r.normal - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
  CHECK(agreesWithOracle(A, B));
}

TEST_CASE("crossed edges of two tilted boxes give an edge-edge contact with the oracle's depth", "[collision][sat]") {
  const double s = std::sqrt(0.5);
  // A: unit cube rolled 45 deg about x (a ridge along x on top); B: rolled 45 deg about y, above it (a ridge
  // along y underneath): the two ridges cross and overlap by 0.1 m.
  const OwnedShape A = boxShape({0.5, 0.5, 0.5}, Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX()).toRotationMatrix(), {0, 0, 0});
  const OwnedShape B = boxShape({0.5, 0.5, 0.5}, Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitY()).toRotationMatrix(), {0.05, -0.03, 2 * s - 0.1});
  const SatResult r = satQuery(A.view(), B.view(), nullptr, true);
  REQUIRE_FALSE(r.separated);
  CHECK(r.kind == AxisKind::EdgeEdge);
  CHECK(r.depth_m == Approx(0.1).epsilon(1e-9));
  CHECK((r.normal - Eigen::Vector3d::UnitZ()).norm() < 1e-9);
  Manifold m;
  buildManifold(A.view(), B.view(), r, m);
  REQUIRE(m.count == 1);
  CHECK((m.points[0].point_a_m - Eigen::Vector3d(0.05, 0, s)).norm() < 1e-9);       // on A's ridge
  CHECK((m.points[0].point_b_m - Eigen::Vector3d(0.05, 0, s - 0.1)).norm() < 1e-9);   // on B's ridge
  CHECK(agreesWithOracle(A, B));
}

TEST_CASE("a small box deep inside a large floe is pushed out through the nearest face", "[collision][sat]") {
  const Polygon2 square = {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  const OwnedShape A = prismShape(square, 2.0, Eigen::Matrix3d::Identity(), {0, 0, 0});
  CounterRng rng(5, RandomStream::IceField, 0, 1);
  const OwnedShape B = boxShape({0.2, 0.2, 0.2}, randomRotation(rng, 0.0), {9.0, 2.0, 0.1});   // yawed only
  const SatResult r = satQuery(A.view(), B.view(), nullptr, true);
  REQUIRE_FALSE(r.separated);
  // Nearest exit: the top face (1.0 - (0.1 - 0.2) = 1.1 to push out), not the side at x = 10 (1.2 + ...).
  const PenetrationOracle o = minkowskiOracle(A, B);
  CHECK(r.depth_m == Approx(o.depth_m).margin(1e-9));
  CHECK((r.normal - o.normal).norm() < 1e-9);
  CHECK(r.depth_m == Approx(1.1).epsilon(1e-12));
}

TEST_CASE("a cached separating axis ends the test after one axis", "[collision][sat]") {
  const OwnedShape A = boxShape({1, 1, 1}, Eigen::Matrix3d::Identity(), {0, 0, 0});
  CounterRng rng(9, RandomStream::IceField, 0, 2);
  const OwnedShape B = boxShape({1, 1, 1}, randomRotation(rng, 1.0), {3.5, 0.5, 0});
  const SatResult first = satQuery(A.view(), B.view(), nullptr, false);
  REQUIRE(first.separated);
  const SatResult again = satQuery(A.view(), B.view(), &first.axis, false);
  CHECK(again.separated);
  CHECK(again.axes_tested == 1);
  // A stale hint that no longer separates costs one axis and changes nothing.
  const OwnedShape C = boxShape({1, 1, 1}, Eigen::Matrix3d::Identity(), {1.5, 0.2, 0.1});
  const SatResult plain = satQuery(A.view(), C.view(), nullptr, false);
  const SatResult hinted = satQuery(A.view(), C.view(), &first.axis, false);
  REQUIRE_FALSE(hinted.separated);
  CHECK(hinted.depth_m == plain.depth_m);
  CHECK(hinted.normal == plain.normal);
}
