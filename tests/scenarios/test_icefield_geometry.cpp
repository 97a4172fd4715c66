// The geometric kit of the ice field generators: the SAT overlap test against an intersection-area oracle,
// clipping, the narrowness measure, and the uniform grid against a scan of all boxes.
#include <catch2/catch.hpp>

#include "kernels/random.hpp"
#include "scenarios/icefield/convex_polygon.hpp"
#include "scenarios/icefield/spatial_grid.hpp"
#include "test_icefield_oracles.hpp"

#include <cmath>

using namespace icetank;
using icefield::Aabb2;

namespace {
// A random convex CCW polygon: n points on a jittered circle, in angle order.
std::vector<Eigen::Vector2d> randomConvex(CounterRng& rng, Eigen::Vector2d centre, double radius, int n) {
  std::vector<Eigen::Vector2d> p;
  for (int k = 0; k < n; ++k) {
    const double a = (k + rng.uniform(0.0, 0.8)) * 2 * 3.14159265358979 / n;
    p.emplace_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}
}  // namespace

TEST_CASE("the SAT test reports overlap exactly when the intersection area is positive", "[scenarios][icefield]") {
  int overlapping = 0, apart = 0;
  for (std::uint64_t key = 0; key < 4000; ++key) {
    CounterRng rng(1, RandomStream::IceField, 7, key);
    const auto a = randomConvex(rng, {0, 0}, 1.0, rng.integer(3, 9));
    const auto b = randomConvex(rng, {rng.uniform(-2.5, 2.5), rng.uniform(-2.5, 2.5)}, rng.uniform(0.2, 1.5), rng.integer(3, 9));
    const double area = test::intersectionArea(a, b);
    const bool sat = icefield::convexPolygonsOverlap(a.data(), int(a.size()), b.data(), int(b.size()));
    if (area > 1e-9) {
      REQUIRE(sat);
      ++overlapping;
    } else if (area == 0.0 && !sat) {
      ++apart;
    }
    if (!sat) REQUIRE(area == 0.0);
  }
  CHECK(overlapping > 500);   // both outcomes were exercised
  CHECK(apart > 500);
}

TEST_CASE("the overlap oracle of the field suites measures the area two squares share", "[scenarios][icefield]") {
  FloeSpec a, b, c;
  a.outline_world_m = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  b.outline_world_m = {{0.5, 0.25}, {1.5, 0.25}, {1.5, 1.25}, {0.5, 1.25}};   // shares 0.5 x 0.75
  c.outline_world_m = {{2, 0}, {3, 0}, {3, 1}, {2, 1}};
  CHECK(test::largestOverlap_m2({a, b, c}) == Approx(0.375));
  CHECK(test::largestOverlap_m2({a, c}) == 0.0);
  CHECK_FALSE(test::convexAndCcw({{0, 0}, {0, 1}, {1, 1}, {1, 0}}));   // clockwise
  CHECK_FALSE(test::convexAndCcw({{0, 0}, {2, 0}, {1, 0.2}, {2, 1}, {0, 1}}));   // concave
}

TEST_CASE("touching polygons count as overlapping, like Boost.Geometry's intersects", "[scenarios][icefield]") {
  const std::vector<Eigen::Vector2d> a{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Eigen::Vector2d> b{{1, 0}, {2, 0}, {2, 1}, {1, 1}};
  const std::vector<Eigen::Vector2d> c{{1 + 1e-9, 0}, {2, 0}, {2, 1}, {1 + 1e-9, 1}};
  CHECK(icefield::convexPolygonsOverlap(a.data(), 4, b.data(), 4));
  CHECK_FALSE(icefield::convexPolygonsOverlap(a.data(), 4, c.data(), 4));
}

TEST_CASE("clipping a polygon to a box keeps the area of the analytic intersection", "[scenarios][icefield]") {
  // A diamond of half-diagonal 1 centred at the origin, clipped to x >= 0: half its area, 1.
  const Eigen::Vector2d diamond[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  Eigen::Vector2d out[8], scratch[8];
  const int n = icefield::clipToBox(diamond, 4, Aabb2{0, -5, 5, 5}, out, scratch);
  CHECK(n == 3);
  CHECK(icefield::signedAreaOf(out, n) == Approx(1.0));
  const int m = icefield::clipToBox(diamond, 4, Aabb2{-0.5, -0.5, 0.5, 0.5}, out, scratch);
  CHECK(m == 4);
  CHECK(icefield::signedAreaOf(out, m) == Approx(1.0));   // the box itself lies inside the diamond
  CHECK(icefield::clipToBox(diamond, 4, Aabb2{2, 2, 3, 3}, out, scratch) == 0);
}

TEST_CASE("the equivalent side ratio of an a x b rectangle is a / b at any angle", "[scenarios][icefield]") {
  for (double angle : {0.0, 0.3, 1.1, 2.5}) {
    const double c = std::cos(angle), s = std::sin(angle);
    Eigen::Vector2d r[4] = {{0, 0}, {4, 0}, {4, 1}, {0, 1}};
    for (auto& p : r) p = Eigen::Vector2d(c * p.x() - s * p.y() + 3, s * p.x() + c * p.y() - 2);
    CHECK(icefield::equivalentAspectRatio(r, 4) == Approx(4.0).epsilon(1e-9));
    const Eigen::Vector2d axis = icefield::principalLongAxis(r, 4);
    CHECK(std::abs(axis.dot(Eigen::Vector2d(c, s))) == Approx(1.0).epsilon(1e-9));
  }
}

TEST_CASE("the uniform grid finds exactly the boxes a scan of all boxes finds", "[scenarios][icefield]") {
  const Aabb2 domain{0, 0, 100, 50};
  icefield::UniformBoxGrid grid(domain, 4.0);
  std::vector<Aabb2> boxes;
  CounterRng rng(9, RandomStream::IceField, 8, 0);
  for (std::uint32_t id = 0; id < 2000; ++id) {
    const double x = rng.uniform(-5, 105), y = rng.uniform(-5, 55), w = rng.uniform(0.1, 12), h = rng.uniform(0.1, 3);
    boxes.push_back({x, y, x + w, y + h});
    grid.insert(id, boxes.back());
  }
  for (int q = 0; q < 300; ++q) {
    const double x = rng.uniform(-10, 110), y = rng.uniform(-10, 60), w = rng.uniform(0.01, 8);
    const Aabb2 query{x, y, x + w, y + w};
    std::vector<std::uint32_t> found;
    grid.anyOverlap(query, [&](std::uint32_t id) { found.push_back(id); return false; });
    std::vector<std::uint32_t> expected;
    for (std::uint32_t id = 0; id < boxes.size(); ++id)
      if (icefield::boxesOverlap(query, boxes[id])) expected.push_back(id);
    std::sort(found.begin(), found.end());
    REQUIRE(found == expected);   // each once, none missed
  }
}
