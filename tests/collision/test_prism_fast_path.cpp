// Prism fast path: for two upright prisms the face axes alone give the same answer as the general SAT
// (every edge-edge axis then duplicates a face axis), bit for bit, including the manifold; a tilted prism
// takes the general path.
#include <catch2/catch.hpp>

#include "collision/detail/manifold.hpp"
#include "collision/detail/sat.hpp"
#include "collision_test_shapes.hpp"

using namespace icetank;
using namespace icetank::collision_detail;
using namespace icetank::collision_test;

TEST_CASE("the prism fast path equals the general SAT for upright prisms", "[collision][prism_fast_path]") {
  int touching = 0;
  for (std::uint64_t trial = 0; trial < 2000; ++trial) {
    CounterRng rng(77, RandomStream::IceField, 3, trial);
    const auto yaw = [&] { return Eigen::AngleAxisd(rng.uniform(0, 2 * M_PI), Eigen::Vector3d::UnitZ()).toRotationMatrix(); };
    const OwnedShape A = prismShape(randomConvexPolygon(rng, rng.integer(3, 10), rng.uniform(1, 4)), rng.uniform(0.3, 2), yaw(), {0, 0, 0});
    const OwnedShape B = prismShape(randomConvexPolygon(rng, rng.integer(3, 10), rng.uniform(1, 4)), rng.uniform(0.3, 2), yaw(),
                                    {rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-1.5, 1.5)});
    REQUIRE(A.view().upright);
    REQUIRE(B.view().upright);
    const SatResult fast = satQuery(A.view(), B.view(), nullptr, true);
    const SatResult general = satQuery(A.view(), B.view(), nullptr, false);
    INFO("trial " << trial);
    REQUIRE(fast.separated == general.separated);
    CHECK(fast.axes_tested <= general.axes_tested);
    if (fast.separated) continue;
    ++touching;
    CHECK(general.kind != AxisKind::EdgeEdge);
    CHECK(fast.kind == general.kind);
    CHECK(fast.depth_m == general.depth_m);
    CHECK(fast.normal == general.normal);
    Manifold mf, mg;
    buildManifold(A.view(), B.view(), fast, mf);
    buildManifold(A.view(), B.view(), general, mg);
    REQUIRE(mf.count == mg.count);
    for (int k = 0; k < mf.count; ++k) {
      CHECK(mf.points[k].point_a_m == mg.points[k].point_a_m);
      CHECK(mf.points[k].depth_m == mg.points[k].depth_m);
      CHECK(mf.points[k].feature_id == mg.points[k].feature_id);
    }
  }
  CHECK(touching > 300);
}

TEST_CASE("a tilted prism is not upright and takes the general SAT", "[collision][prism_fast_path]") {
  const Polygon2 square = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const OwnedShape A = prismShape(square, 1.0, Eigen::Matrix3d::Identity(), {0, 0, 0});
  const OwnedShape B = prismShape(square, 1.0, tilt, {1.9, 1.9, 0.9});
  CHECK_FALSE(B.view().upright);
  const SatResult r = satQuery(A.view(), B.view(), nullptr, true);
  const SatResult g = satQuery(A.view(), B.view(), nullptr, false);
  CHECK(r.axes_tested == g.axes_tested);   // no fast path taken
  const PenetrationOracle o = minkowskiOracle(A, B);
  REQUIRE(r.separated == !o.overlapping);
  if (o.overlapping) CHECK(r.depth_m == Approx(o.depth_m).margin(2e-7));
}
