// Size-distributed ice field and the floe size laws (docs/icefield.md, "Size-distributed field").
#include <catch2/catch.hpp>

#include "scenarios/icefield/ice_field.hpp"
#include "scenarios/icefield/size_distribution.hpp"
#include "test_icefield_oracles.hpp"

#include <cmath>

using namespace icetank;

namespace {
IceFieldSpec sizeSpec(double c, IceFieldSpec::SizeLaw law = IceFieldSpec::SizeLaw::PowerLaw) {
  IceFieldSpec s;
  s.kind = IceFieldSpec::Kind::SizeDistributed;
  s.shape = IceFieldSpec::Shape::Polygonal;
  s.x_min_m = 5; s.x_max_m = 45; s.y_min_m = -8; s.y_max_m = 8;
  s.concentration = c;
  s.d_min_m = 0.5; s.d_max_m = 3.0;
  s.size_law = law;
  s.size_exponent = 2.0;
  s.size_median_m = 1.0; s.size_sigma = 0.5;
  s.n_fails = 256;
  s.seed = 5;
  return s;
}
const TankSpec kTank{50, 20, 3, true};
}  // namespace

TEST_CASE("power-law sizes have the analytic mean of the truncated law", "[scenarios][icefield]") {
  IceFieldSpec s = sizeSpec(0.5);
  // p(d) = C d^-2 on [a, b]: C = 1 / (1/a - 1/b), E[d] = C ln(b/a), E[d^2] = C (b - a).
  const double a = 0.5, b = 3.0, C = 1.0 / (1.0 / a - 1.0 / b);
  const int n = 40000;
  double sum = 0, sum2 = 0, lo = 1e9, hi = 0;
  for (int i = 0; i < n; ++i) {
    CounterRng rng(17, RandomStream::IceField, 50, static_cast<std::uint64_t>(i));
    const double d = icefield::sampleFloeSize(s, rng);
    sum += d; sum2 += d * d; lo = std::min(lo, d); hi = std::max(hi, d);
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  CHECK(mean == Approx(C * std::log(b / a)).margin(4 * std::sqrt(var / n)));
  CHECK(icefield::meanSquaredSize(s) == Approx(C * (b - a)).epsilon(1e-12));
  CHECK(lo >= a);
  CHECK(hi <= b);
}

TEST_CASE("drawn sizes come largest first and their squares add up to the target ice area", "[scenarios][icefield]") {
  const IceFieldSpec s = sizeSpec(0.5, IceFieldSpec::SizeLaw::LogNormal);
  const auto sizes = icefield::drawFloeSizes(s, 200.0, 2);
  REQUIRE(sizes.size() > 20);
  double sum = 0;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    sum += sizes[i] * sizes[i];
    CHECK(sizes[i] >= s.d_min_m);
    CHECK(sizes[i] <= s.d_max_m);
    if (i > 0) CHECK(sizes[i] <= sizes[i - 1]);
  }
  CHECK(sum <= 200.0 + 1e-9);
  CHECK(sum >= 200.0 - s.d_min_m * s.d_min_m);
}

TEST_CASE("a size-distributed field at 40 % places every floe without overlap and meets the target", "[scenarios][icefield]") {
  for (auto law : {IceFieldSpec::SizeLaw::PowerLaw, IceFieldSpec::SizeLaw::LogNormal}) {
    const IceFieldSpec spec = sizeSpec(0.4, law);
    const IceFieldResult r = generateIceField(spec, IceProperties{}, FluidProperties{}, kTank);
    REQUIRE(r.floes.size() > 50);
    CHECK(r.stats.target_reached);
    CHECK(r.stats.achieved_concentration == Approx(0.4).margin(0.01));
    CHECK(test::largestOverlap_m2(r.floes) == 0.0);
    CHECK(test::verticesOutside(r.floes, spec) == 0);
    CHECK(test::nonConvexCount(r.floes) == 0);
    for (std::size_t i = 0; i < r.floes.size(); ++i) {   // size d: a polygon of area d^2 within the bounds
      const double d = r.nominal_size_m[i].x();
      CHECK(d >= spec.d_min_m * (1 - 1e-12));
      CHECK(d <= spec.d_max_m * (1 + 1e-12));
      CHECK(test::shoelaceArea(r.floes[i].outline_world_m) == Approx(d * d).epsilon(1e-9));
    }
  }
}

TEST_CASE("a size-distributed field that runs out of room reports what it achieved", "[scenarios][icefield]") {
  IceFieldSpec spec = sizeSpec(0.9);
  spec.x_max_m = 15; spec.y_min_m = -3; spec.y_max_m = 3;   // 10 x 6 m: quick
  spec.n_fails = 32;
  const IceFieldResult r = generateIceField(spec, IceProperties{}, FluidProperties{}, kTank);
  CHECK_FALSE(r.stats.target_reached);
  CHECK_FALSE(r.stats.notes.empty());
  CHECK(r.stats.achieved_concentration < 0.9);
  CHECK(test::largestOverlap_m2(r.floes) == 0.0);
}
