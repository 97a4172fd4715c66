// The paper's randomly-distributed ice field (Metrikin 2014, Sec. 4.3.2, Fig. 12-14, Alg. 2-3).
#include <catch2/catch.hpp>

#include "kernels/runtime.hpp"
#include "scenarios/icefield/candidate_polygon.hpp"
#include "scenarios/icefield/ice_field.hpp"
#include "test_icefield_oracles.hpp"

using namespace icetank;

namespace {
// An 8 x 3 m field in a 10 x 4 m tank with the paper's Fig. 15 generation parameters.
IceFieldSpec paperSpec(IceFieldSpec::Shape shape, double concentration, std::uint64_t seed = 7) {
  IceFieldSpec s;
  s.kind = IceFieldSpec::Kind::Random;
  s.shape = shape;
  s.x_min_m = 1; s.x_max_m = 9; s.y_min_m = -1.5; s.y_max_m = 1.5;
  s.concentration = concentration;
  s.seed = seed;
  s.d_min_m = 0.1; s.d_max_m = 0.5; s.margin_b_m = 1; s.n_size = 3; s.d_lim = 3; s.n_ver = 8; s.t_m = 0.1;
  s.n_fails = 1024; s.j_pos = 0.1; s.j_rot = 0.2; s.n_expand = 7; s.n_trials = 64;
  return s;
}
TankSpec smallTank() { return TankSpec{10, 4, 2, true}; }
}  // namespace

TEST_CASE("the size sub-intervals start with the largest and tile [d_min, d_max] (Fig. 12, 14)", "[scenarios][icefield]") {
  const Eigen::Vector2d lo(0.1, 0.1), hi(0.5, 0.5);
  const auto first = icefield::sizeSubInterval(lo, hi, 4, 1);
  CHECK(first.d_min_m.x() == Approx(0.4));
  CHECK(first.d_max_m.x() == Approx(0.5));
  const auto last = icefield::sizeSubInterval(lo, hi, 4, 4);
  CHECK(last.d_min_m.y() == Approx(0.1));
  CHECK(last.d_max_m.y() == Approx(0.2));
  for (int i = 1; i < 4; ++i)   // each interval's lower bound is the next one's upper bound
    CHECK(icefield::sizeSubInterval(lo, hi, 4, i).d_min_m.x() ==
          Approx(icefield::sizeSubInterval(lo, hi, 4, i + 1).d_max_m.x()));
}

TEST_CASE("algorithm 2 limits the side ratio of both interval bounds to d_lim", "[scenarios][icefield]") {
  icefield::SizeInterval s;
  s.d_min_m = {0.1, 0.5};   // y/x = 5 > 3  -> y = 0.3
  s.d_max_m = {1.2, 0.2};   // x/y = 6 > 3  -> x = 0.6
  const auto c = icefield::correctNarrowness(s, 3.0);
  CHECK(c.d_min_m.x() == Approx(0.1));
  CHECK(c.d_min_m.y() == Approx(0.3));
  CHECK(c.d_max_m.x() == Approx(0.6));
  CHECK(c.d_max_m.y() == Approx(0.2));
  const auto unchanged = icefield::correctNarrowness({{0.2, 0.3}, {0.4, 0.5}}, 3.0);
  CHECK(unchanged.d_min_m == Eigen::Vector2d(0.2, 0.3));
  CHECK(unchanged.d_max_m == Eigen::Vector2d(0.4, 0.5));
}

TEST_CASE("the Fig. 13 construction gives convex counter-clockwise N_ver-gons in the unit square", "[scenarios][icefield]") {
  for (int n_ver : {3, 4, 5, 8, 16}) {
    for (std::uint64_t key = 0; key < 200; ++key) {
      CounterRng rng(3, RandomStream::IceField, 99, key);
      Eigen::Vector2d v[icefield::kMaxCandidateVertices];
      const int n = icefield::randomConvexPolygonInUnitSquare(n_ver, 0.1, rng, v);
      REQUIRE(n == n_ver);
      std::vector<Eigen::Vector2d> p(v, v + n);
      REQUIRE(test::convexAndCcw(p));
      for (const auto& q : p) {
        REQUIRE(q.x() >= 0.0);
        REQUIRE(q.x() <= 1.0);
        REQUIRE(q.y() >= 0.0);
        REQUIRE(q.y() <= 1.0);
      }
    }
  }
}

TEST_CASE("a candidate polygon has the bounding-box centre at the origin and the area d_x d_y", "[scenarios][icefield]") {
  CounterRng rng(5, RandomStream::IceField, 0, 0);
  Eigen::Vector2d v[icefield::kMaxCandidateVertices];
  const int n = icefield::makeCandidatePolygon(IceFieldSpec::Shape::Polygonal, 8, 0.1, {0.3, 0.2}, rng, v);
  std::vector<Eigen::Vector2d> p(v, v + n);
  CHECK(test::shoelaceArea(p) == Approx(0.06).epsilon(1e-12));
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& q : p) { x0 = std::min(x0, q.x()); x1 = std::max(x1, q.x()); y0 = std::min(y0, q.y()); y1 = std::max(y1, q.y()); }
  CHECK(x0 + x1 == Approx(0.0).margin(1e-12));
  CHECK(y0 + y1 == Approx(0.0).margin(1e-12));
  CHECK((x1 - x0) / (y1 - y0) == Approx(1.5).epsilon(1e-12));   // the box keeps the d_x : d_y proportions
}

TEST_CASE("the paper's algorithm places non-overlapping floes strictly inside the field rectangle", "[scenarios][icefield]") {
  for (auto shape : {IceFieldSpec::Shape::Rectangular, IceFieldSpec::Shape::Polygonal}) {
    const IceFieldSpec spec = paperSpec(shape, 0.5);
    const IceFieldResult r = generateIceField(spec, IceProperties{}, FluidProperties{}, smallTank());
    REQUIRE(r.floes.size() > 40);   // 12 m^2 of mostly largest-class floes (~0.25 m^2)
    CHECK(test::largestOverlap_m2(r.floes) == 0.0);
    CHECK(test::verticesOutside(r.floes, spec) == 0);
    CHECK(test::nonConvexCount(r.floes) == 0);
  }
}

TEST_CASE("the paper's algorithm meets a 50 % target by cutting the last floe", "[scenarios][icefield]") {
  for (auto shape : {IceFieldSpec::Shape::Rectangular, IceFieldSpec::Shape::Polygonal}) {
    const IceFieldSpec spec = paperSpec(shape, 0.5);
    const IceFieldResult r = generateIceField(spec, IceProperties{}, FluidProperties{}, smallTank());
    CHECK(r.stats.target_reached);
    CHECK(r.stats.achieved_concentration == Approx(0.5).margin(0.01));
    CHECK(test::totalArea_m2(r.floes) / 24.0 == Approx(r.stats.achieved_concentration).epsilon(1e-9));
    CHECK(r.stats.floe_count == static_cast<std::int64_t>(r.floes.size()));
  }
}

TEST_CASE("paper floes keep their size within [d_min, d_max] per axis and their area d_x d_y", "[scenarios][icefield]") {
  for (auto shape : {IceFieldSpec::Shape::Rectangular, IceFieldSpec::Shape::Polygonal}) {
    const IceFieldSpec spec = paperSpec(shape, 0.5, 11);
    const IceFieldResult r = generateIceField(spec, IceProperties{}, FluidProperties{}, smallTank());
    REQUIRE(r.nominal_size_m.size() == r.floes.size());
    // The last floe is cut to meet the target (Fig. 14), so it alone may be smaller than d_min.
    for (std::size_t i = 0; i + 1 < r.floes.size(); ++i) {
      const Eigen::Vector2d d = r.nominal_size_m[i];
      CHECK(d.minCoeff() >= 0.1 - 1e-12);
      CHECK(d.maxCoeff() <= 0.5 + 1e-12);
      CHECK(d.maxCoeff() / d.minCoeff() <= spec.d_lim + 1e-12);
      CHECK(test::shoelaceArea(r.floes[i].outline_world_m) == Approx(d.x() * d.y()).epsilon(1e-9));
      if (shape == IceFieldSpec::Shape::Rectangular) {   // the sides themselves are d_x and d_y
        const auto& p = r.floes[i].outline_world_m;
        CHECK((p[1] - p[0]).norm() == Approx(d.x()).epsilon(1e-9));
        CHECK((p[2] - p[1]).norm() == Approx(d.y()).epsilon(1e-9));
      }
    }
  }
}

TEST_CASE("the paper's algorithm fills the largest size class first", "[scenarios][icefield]") {
  const IceFieldResult r = generateIceField(paperSpec(IceFieldSpec::Shape::Rectangular, 0.5), IceProperties{},
                                            FluidProperties{}, smallTank());
  REQUIRE(r.floes.size() > 10);
  // Class 1 is [0.367, 0.5] m: the first floe is from it, and sizes of later classes never come first.
  CHECK(r.nominal_size_m.front().x() >= 0.1 + 2 * 0.4 / 3 - 1e-12);
  CHECK(r.nominal_size_m.back().x() < r.nominal_size_m.front().x());
}

TEST_CASE("a target above 0.8 is tried and reported with a note", "[scenarios][icefield]") {
  IceFieldSpec spec = paperSpec(IceFieldSpec::Shape::Rectangular, 0.85);
  spec.x_max_m = 3; spec.y_min_m = -0.5; spec.y_max_m = 0.5;   // 2 x 1 m: quick
  spec.n_fails = 128;
  const IceFieldResult r = generateIceField(spec, IceProperties{}, FluidProperties{}, smallTank());
  REQUIRE(!r.stats.notes.empty());
  CHECK(r.stats.achieved_concentration <= 0.85 + 1e-9);
  CHECK(r.stats.achieved_concentration > 0.3);
  CHECK(test::largestOverlap_m2(r.floes) == 0.0);
}

TEST_CASE("the paper's field is the same for a seed at 1 and 2 threads and differs between seeds", "[scenarios][icefield]") {
  const IceFieldSpec spec = paperSpec(IceFieldSpec::Shape::Polygonal, 0.4, 21);
  Runtime* rt = Runtime::instance();
  REQUIRE(rt != nullptr);
  const int threads = rt->threads();
  rt->setThreads(1);
  const auto a = test::fieldDigest(generateIceField(spec, IceProperties{}, FluidProperties{}, smallTank()).floes);
  rt->setThreads(2);
  const auto b = test::fieldDigest(generateIceField(spec, IceProperties{}, FluidProperties{}, smallTank()).floes);
  IceFieldSpec other = spec;
  other.seed = 22;
  const auto c = test::fieldDigest(generateIceField(other, IceProperties{}, FluidProperties{}, smallTank()).floes);
  rt->setThreads(threads);
  CHECK(a == b);
  CHECK(a != c);
}
