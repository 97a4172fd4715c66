// Floe buffers: closed-form prism mass properties and batch compaction with stable ids.
#include <catch2/catch.hpp>

#include "kernels/geometry/polygon.hpp"
#include "kernels/world/floes.hpp"

#include <cmath>

using namespace icetank;

namespace {
FloeSpec rectangle(double x0, double y0, double a, double b, double h) {
  FloeSpec s;
  s.outline_world_m = {{x0, y0}, {x0 + a, y0}, {x0 + a, y0 + b}, {x0, y0 + b}};
  s.thickness_m = h;
  s.density_kgpm3 = 900;
  return s;
}
}  // namespace

TEST_CASE("a rectangular prism has the analytic mass, centroid and principal inertia", "[kernels][floes]") {
  const double a = 4, b = 2, h = 0.5, rho = 900;
  const auto mp = prismMassProperties({{1, 1}, {1 + a, 1}, {1 + a, 1 + b}, {1, 1 + b}}, h, rho);
  const double m = rho * a * b * h;
  CHECK(mp.mass_kg == Approx(m).epsilon(1e-14));
  CHECK(mp.centroid_m.x() == Approx(1 + a / 2).epsilon(1e-14));
  CHECK(mp.centroid_m.y() == Approx(1 + b / 2).epsilon(1e-14));
  CHECK(mp.principal_inertia_kgm2.x() == Approx(m * (b * b + h * h) / 12).epsilon(1e-12));
  CHECK(mp.principal_inertia_kgm2.y() == Approx(m * (a * a + h * h) / 12).epsilon(1e-12));
  CHECK(mp.principal_inertia_kgm2.z() == Approx(m * (a * a + b * b) / 12).epsilon(1e-12));
}

TEST_CASE("a rotated rectangle's principal frame is found and its inertia is unchanged", "[kernels][floes]") {
  const double a = 3, b = 1, h = 0.4, t = 0.6;
  Polygon2 p;
  for (const auto& v : {Eigen::Vector2d(-a / 2, -b / 2), Eigen::Vector2d(a / 2, -b / 2), Eigen::Vector2d(a / 2, b / 2),
                        Eigen::Vector2d(-a / 2, b / 2)})
    p.push_back(Eigen::Rotation2Dd(t) * v + Eigen::Vector2d(5, -2));
  const auto mp = prismMassProperties(p, h, 900);
  const double m = 900 * a * b * h;
  CHECK(std::remainder(mp.principal_angle_rad - t, M_PI / 2) == Approx(0).margin(1e-12));
  const double lo = std::min(mp.principal_inertia_kgm2.x(), mp.principal_inertia_kgm2.y());
  CHECK(lo == Approx(m * (b * b + h * h) / 12).epsilon(1e-12));
  CHECK(mp.principal_inertia_kgm2.z() == Approx(m * (a * a + b * b) / 12).epsilon(1e-12));
}

TEST_CASE("removing and appending floes in one batch keeps stable ids and shapes", "[kernels][floes]") {
  FloeBuffers f;
  std::vector<FloeSpec> specs;
  for (int i = 0; i < 10; ++i) specs.push_back(rectangle(10.0 * i, 0, 1.0 + i, 2.0, 0.5));
  f.append(specs);
  REQUIRE(f.size() == 10);
  FloeBatch batch;
  batch.remove_indices = {7, 2, 3};
  batch.append.push_back(rectangle(-5, -5, 1, 1, 0.3));
  batch.append.back().parent_id = 2;
  f.applyBatch(batch, 1.5);
  REQUIRE(f.size() == 8);
  const FloeId expected[] = {0, 1, 4, 5, 6, 8, 9, 10};
  for (int i = 0; i < 8; ++i) {
    CHECK(f.id(i) == expected[i]);
    if (expected[i] < 10) {
      // Area tells which rectangle it was: (1 + id) * 2.
      CHECK(f.area_m2(i) == Approx(2.0 * (1.0 + static_cast<double>(expected[i]))).epsilon(1e-14));
      const auto w = f.outlineWorld(i);
      CHECK(std::abs(signedArea(w)) == Approx(f.area_m2(i)).epsilon(1e-12));
    }
  }
  CHECK(f.parent_id(7) == 2);
  CHECK(f.birth_time_s(7) == 1.5);
  CHECK(f.aabb_min_m(7, 0) == Approx(-5).margin(1e-12));
  CHECK(f.aabb_max_m(7, 1) == Approx(-4).margin(1e-12));
}
