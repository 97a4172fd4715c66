// Contact manifolds (clipping, reduction to four points, feature ids): a box resting flat on a box has its
// four bottom corners at the penetration depth; a polygon face clipped to more than four points is reduced
// to four, keeping the deepest; feature ids stay the same while the same features touch.
#include <catch2/catch.hpp>

#include "collision/detail/manifold.hpp"
#include "collision/detail/sat.hpp"
#include "collision_test_shapes.hpp"

#include <set>

using namespace icetank;
using namespace icetank::collision_detail;
using namespace icetank::collision_test;

namespace {
Manifold contact(const OwnedShape& A, const OwnedShape& B) {
  const SatResult r = satQuery(A.view(), B.view(), nullptr, true);
  REQUIRE_FALSE(r.separated);
  Manifold m;
  buildManifold(A.view(), B.view(), r, m);
  return m;
}
}  // namespace

TEST_CASE("a box resting flat on a larger box has four contacts at its bottom corners with the penetration depth",
          "[collision][manifold]") {
  const double pen = 0.01;
  const OwnedShape ground = boxShape({5, 5, 1}, Eigen::Matrix3d::Identity(), {0, 0, -1});
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d c(0.5, -0.3, 0.5 - pen);
  const OwnedShape box = boxShape({1, 0.5, 0.5}, yaw, c);
  const Manifold m = contact(ground, box);
  REQUIRE(m.count == 4);
  CHECK((m.normal - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
  std::set<std::uint32_t> ids;
  for (int k = 0; k < 4; ++k) {
    const ManifoldPoint& p = m.points[k];
    CHECK(p.depth_m == Approx(pen).epsilon(1e-9));
    CHECK(p.point_a_m.z() == Approx(0).margin(1e-12));      // on the ground's top face
    CHECK(p.point_b_m.z() == Approx(-pen).epsilon(1e-9));   // the box's bottom corners
    // Each point is one of the box's bottom corners.
    const Eigen::Vector3d local = yaw.transpose() * (p.point_b_m - c);
    CHECK(std::abs(local.x()) == Approx(1).epsilon(1e-9));
    CHECK(std::abs(local.y()) == Approx(0.5).epsilon(1e-9));
    ids.insert(p.feature_id);
  }
  CHECK(ids.size() == 4);
  // The reverse order of the pair flips the normal and swaps the witness points.
  const Manifold r = contact(box, ground);
  REQUIRE(r.count == 4);
  CHECK((r.normal + Eigen::Vector3d::UnitZ()).norm() < 1e-12);
  for (int k = 0; k < 4; ++k) CHECK(r.points[k].depth_m == Approx(pen).epsilon(1e-9));
}

TEST_CASE("a clipped octagon is reduced to four points including the deepest", "[collision][manifold]") {
  Polygon2 oct;
  for (int k = 0; k < 8; ++k) oct.emplace_back(2 * std::cos(k * M_PI / 4), 2 * std::sin(k * M_PI / 4));
  const OwnedShape ground = boxShape({10, 10, 1}, Eigen::Matrix3d::Identity(), {0, 0, -1});
  // Slightly tilted so that one corner is deepest; the bottom face is the incident face (8 clipped points).
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.01, Eigen::Vector3d(1, 0.3, 0).normalized()).toRotationMatrix();
  const OwnedShape floe = prismShape(oct, 1.0, tilt, {0, 0, 0.45});
  const Manifold m = contact(ground, floe);
  REQUIRE(m.count == 4);
  double deepest = -1;
  for (const auto& v : floe.worldVertices()) deepest = std::max(deepest, -v.z());
  double got = -1;
  for (int k = 0; k < 4; ++k) {
    got = std::max(got, m.points[k].depth_m);
    CHECK(m.points[k].depth_m == Approx(-m.points[k].point_b_m.z()).margin(1e-12));
  }
  CHECK(got == Approx(deepest).epsilon(1e-12));
  // The four points span a large part of the octagon (area of the kept quadrilateral >= half the octagon's).
  auto area = [&](int i, int j, int k) {
    return 0.5 * std::abs((m.points[j].point_b_m - m.points[i].point_b_m).cross(m.points[k].point_b_m - m.points[i].point_b_m).z());
  };
  CHECK(area(0, 1, 2) + area(0, 2, 3) >= 0.5 * 8 * 2 * std::sin(M_PI / 4) * 0.5 * 2);
}

TEST_CASE("feature ids stay the same while the same features touch", "[collision][manifold]") {
  Polygon2 hex;
  for (int k = 0; k < 6; ++k) hex.emplace_back(3 * std::cos(k * M_PI / 3), 3 * std::sin(k * M_PI / 3));
  const OwnedShape A = prismShape(hex, 1.0, Eigen::Matrix3d::Identity(), {0, 0, 0});
  // B overlaps A's +x side, then slides a little along y and sinks a little deeper: the same features.
  const OwnedShape B1 = prismShape(hex, 1.0, Eigen::Matrix3d::Identity(), {5.15, 0.30, 0.2});
  const OwnedShape B2 = prismShape(hex, 1.0, Eigen::Matrix3d::Identity(), {5.14, 0.32, 0.21});
  const Manifold m1 = contact(A, B1), m2 = contact(A, B2);
  REQUIRE(m1.count == m2.count);
  REQUIRE(m1.count >= 2);
  std::multiset<std::uint32_t> f1, f2;
  for (int k = 0; k < m1.count; ++k) {
    f1.insert(m1.points[k].feature_id);
    f2.insert(m2.points[k].feature_id);
  }
  CHECK(f1 == f2);
  CHECK(std::set<std::uint32_t>(f1.begin(), f1.end()).size() == f1.size());   // distinct within the manifold
}
