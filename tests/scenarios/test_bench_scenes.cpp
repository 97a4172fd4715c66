// Benchmark scenes: the floes are convex with 5-10 vertices, sizes within bounds, float at the prism
// equilibrium, never overlap (checked with a plain 2D separating-line test), reach the requested
// concentration, and the same seed gives the same field.
#include <catch2/catch.hpp>

#include "kernels/geometry/polygon.hpp"
#include "fracture/plate_formulas.hpp"
#include "scenarios/bench/bench_fracture_scene.hpp"
#include "scenarios/bench/bench_scenes.hpp"

#include <algorithm>
#include <memory>

using namespace icetank;

namespace {
// True when some edge of p or q is a separating line of the two convex CCW polygons (touching counts).
bool separated2d(const Polygon2& p, const Polygon2& q) {
  for (const Polygon2* a : {&p, &q}) {
    const Polygon2& b = a == &p ? q : p;
    for (std::size_t k = 0; k < a->size(); ++k) {
      const Eigen::Vector2d e = (*a)[(k + 1) % a->size()] - (*a)[k];
      const Eigen::Vector2d n(e.y(), -e.x());
      double bmin = 1e300;
      for (const auto& v : b) bmin = std::min(bmin, n.dot(v - (*a)[k]));
      if (bmin >= 0) return true;
    }
  }
  return false;
}
}  // namespace

TEST_CASE("benchmark floes are convex, within size bounds, at equilibrium and never overlap", "[scenarios][bench_scenes]") {
  const double h = 0.8;
  const World w = makeBenchmarkField(1500, 0.8, 3, 12, h, 9);
  REQUIRE(w.floes.size() == 1500);
  std::vector<Polygon2> outlines;
  for (std::int64_t i = 0; i < w.floes.size(); ++i) {
    const Polygon2 o = w.floes.outlineWorld(i);
    CHECK(o.size() >= 5);
    CHECK(o.size() <= 10);
    CHECK(isConvex(o));
    CHECK(isCounterClockwise(o));
    const double ext = std::max(w.floes.aabb_max_m(i, 0) - w.floes.aabb_min_m(i, 0), w.floes.aabb_max_m(i, 1) - w.floes.aabb_min_m(i, 1));
    CHECK(ext <= 12 + 0.8 * 3);   // a cell plus its node jitter (0.2 d_min on each side)
    CHECK(ext >= 0.4 * 3);
    // Archimedes for a prism: draft = h rho_i / rho_w, so the centre sits at h (0.5 - rho_i / rho_w).
    CHECK(w.floes.position_m(i, 2) == Approx(h * (0.5 - 900.0 / 1025.0)).epsilon(1e-12));
    outlines.push_back(o);
  }
  int close_pairs = 0;
  for (std::size_t i = 0; i < outlines.size(); ++i)
    for (std::size_t j = i + 1; j < outlines.size(); ++j) {
      const std::int64_t a = static_cast<std::int64_t>(i), b = static_cast<std::int64_t>(j);
      if (w.floes.aabb_min_m(a, 0) > w.floes.aabb_max_m(b, 0) || w.floes.aabb_min_m(b, 0) > w.floes.aabb_max_m(a, 0) ||
          w.floes.aabb_min_m(a, 1) > w.floes.aabb_max_m(b, 1) || w.floes.aabb_min_m(b, 1) > w.floes.aabb_max_m(a, 1))
        continue;
      ++close_pairs;
      CHECK(separated2d(outlines[i], outlines[j]));
    }
  INFO("close pairs " << close_pairs);
  CHECK(close_pairs > 100);   // the test has teeth: many AABBs overlap
}

TEST_CASE("benchmark fields reach the requested concentration", "[scenarios][bench_scenes]") {
  for (double c : {0.3, 0.5, 0.7}) {
    const World w = makeBenchmarkField(4000, c, 5, 20, 1.0, 4);
    CHECK(floeConcentration(w) == Approx(c).epsilon(0.03));
  }
}

TEST_CASE("benchmark fields have four walls around them, a berth and a box vessel on request", "[scenarios][bench_scenes]") {
  World w = makeBenchmarkField(500, 0.7, 5, 20, 1.0, 2);
  REQUIRE(w.bodies.size() == 4);
  double fx_min = 1e300;
  for (std::int64_t i = 0; i < w.floes.size(); ++i) fx_min = std::min(fx_min, w.floes.aabb_min_m(i, 0));
  CHECK(w.bodies[0].aabb_max_m.x() == Approx(fx_min - kVesselBerth_m).margin(1e-9));
  for (const RigidBody& b : w.bodies) CHECK(b.role == BodyRole::Wall);
  const std::size_t v = addBoxVessel(w, 1.0, 2.0);
  CHECK(w.vessel == static_cast<int>(v));
  const RigidBody& hull = w.bodies[v];
  CHECK(hull.aabb_max_m.x() == Approx(fx_min + 2.0).margin(1e-9));
  CHECK((hull.aabb_max_m - hull.aabb_min_m - Eigen::Vector3d(100, 20, 10)).norm() < 1e-9);
  CHECK(hull.velocity_mps.x() == 1.0);
  CHECK(hull.aabb_min_m.x() > w.bodies[0].aabb_max_m.x());   // inside the tank
}

TEST_CASE("the same seed gives the same benchmark field and another seed a different one", "[scenarios][bench_scenes]") {
  const auto a = makeBenchmarkFloes(300, 0.75, 5, 20, 1.0, 1);
  const auto b = makeBenchmarkFloes(300, 0.75, 5, 20, 1.0, 1);
  const auto c = makeBenchmarkFloes(300, 0.75, 5, 20, 1.0, 2);
  REQUIRE(a.size() == b.size());
  bool all_same = true, any_diff = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    all_same = all_same && a[i].outline_world_m == b[i].outline_world_m;
    any_diff = any_diff || a[i].outline_world_m != c[i].outline_world_m;
  }
  CHECK(all_same);
  CHECK(any_diff);
  CHECK_THROWS_AS(makeBenchmarkFloes(10, 1.5, 5, 20, 1.0, 1), std::invalid_argument);
  // Slices are the same floes as the whole call (makeBenchmarkField builds large fields in slices).
  const auto s0 = makeBenchmarkFloes(300, 0.75, 5, 20, 1.0, 1, 0, 128);
  const auto s1 = makeBenchmarkFloes(300, 0.75, 5, 20, 1.0, 1, 128, 172);
  REQUIRE(s0.size() + s1.size() == a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    CHECK(a[i].outline_world_m == (i < 128 ? s0[i] : s1[i - 128]).outline_world_m);
  CHECK_THROWS_AS(makeBenchmarkFloes(300, 0.75, 5, 20, 1.0, 1, 200, 101), std::invalid_argument);
  // The field's buffers are reserved to the exact vertex count: nothing over-allocated.
  const World w = makeBenchmarkField(300, 0.75, 5, 20, 1.0, 1);
  std::size_t vertices = 0;
  for (const auto& f : a) vertices += f.outline_world_m.size();
  CHECK(w.floes.vertices_m.extent(0) == vertices);
  CHECK(w.floes.capacity() == 300);
}

TEST_CASE("the fracture benchmark scene loads every floe between 0.3 and 4 times the bending load",
          "[scenarios][bench_scenes]") {
  World w;
  CrushingPatches patches;
  FractureBenchOptions o;
  o.floes = 40;
  makeFractureBenchScene(o, w, patches);
  REQUIRE(w.floes.size() == 40);
  CHECK(patches.patches.size() == 40 + 10);   // a second patch on every 4th floe
  // P* of PHYSICS.md §2 for h = 0.5 m, E = 5 GPa, nu = 0.3, sigma_f = 0.5 MPa, load area 0.5 m^2.
  const PlateProperties plate = plateProperties(0.5, 5e9, 0.3, 1025, 9.81);
  const double p_star = 5e5 * M_PI * 0.25 / (6 * wedgeStressFactor(loadRadius_m(0.5) / characteristicLength_m(plate)));
  for (const CrushingPatch& p : patches.patches) {
    CHECK(-p.force_N.z() >= 0.3 * p_star);
    CHECK(-p.force_N.z() <= 4.0 * p_star);
    CHECK(p.floe_index >= 0);
    CHECK((w.floes.flags(p.floe_index) & kFloeBreakable) != 0);
  }
  CrushingPatches again;
  const auto w2 = std::make_unique<World>();
  makeFractureBenchScene(o, *w2, again);
  CHECK(again.patches.size() == patches.patches.size());
  CHECK(again.patches.back().force_N == patches.patches.back().force_N);   // deterministic
}
