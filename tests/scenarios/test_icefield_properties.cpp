// Per-floe ice properties from distributions, equilibrium height and breakable flags of generated floes.
#include <catch2/catch.hpp>

#include "scenarios/icefield/ice_field.hpp"
#include "scenarios/icefield/property_distributions.hpp"
#include "test_icefield_oracles.hpp"

#include <cmath>

using namespace icetank;

namespace {
struct Moments { double mean, sd, lo, hi; };
Moments sample(const Distribution& d, int n) {
  double s = 0, s2 = 0, lo = 1e300, hi = -1e300;
  for (int i = 0; i < n; ++i) {
    CounterRng rng(4, RandomStream::IceProperties, 1, static_cast<std::uint64_t>(i));
    const double x = icefield::sampleDistribution(d, rng);
    s += x; s2 += x * x; lo = std::min(lo, x); hi = std::max(hi, x);
  }
  const double mean = s / n;
  return {mean, std::sqrt(s2 / n - mean * mean), lo, hi};
}
}  // namespace

TEST_CASE("samples of each law have the requested mean and standard deviation", "[scenarios][icefield]") {
  const int n = 40000;
  const Distribution laws[] = {{Distribution::Kind::Normal, 1.0, 0.2},
                               {Distribution::Kind::LogNormal, 5e5, 0.3},
                               {Distribution::Kind::Uniform, 2e6, 5e5}};
  for (const Distribution& d : laws) {
    const Moments m = sample(d, n);
    const double mean = icefield::distributionMean(d), sd = icefield::distributionStdDev(d);
    CHECK(m.mean == Approx(mean).margin(4 * sd / std::sqrt(n)));   // 4 standard errors
    CHECK(m.sd == Approx(sd).epsilon(0.03));
  }
  // Closed forms the oracle itself uses: lognormal mean = median exp(s^2 / 2); uniform sd = half width / sqrt 3.
  CHECK(icefield::distributionMean({Distribution::Kind::LogNormal, 2.0, 0.5}) == Approx(2.0 * std::exp(0.125)));
  CHECK(icefield::distributionStdDev({Distribution::Kind::Uniform, 0.0, 3.0}) == Approx(std::sqrt(3.0)));
  const Moments c = sample({Distribution::Kind::Constant, 0.7, 0.5}, 100);
  CHECK(c.lo == 0.7);
  CHECK(c.hi == 0.7);
}

TEST_CASE("draws are clamped to the distribution's bounds", "[scenarios][icefield]") {
  const Distribution d{Distribution::Kind::Normal, 1.0, 0.5, 0.8, 1.3};
  const Moments m = sample(d, 20000);
  CHECK(m.lo == 0.8);   // the tails pile up on the bounds
  CHECK(m.hi == 1.3);
}

TEST_CASE("generated floes carry their own draws, float at equilibrium and are breakable above L h^2", "[scenarios][icefield]") {
  IceFieldSpec spec;
  spec.kind = IceFieldSpec::Kind::Grid;
  spec.shape = IceFieldSpec::Shape::Rectangular;
  spec.x_min_m = 1; spec.x_max_m = 41; spec.y_min_m = -5; spec.y_max_m = 5;
  spec.concentration = 0.6; spec.d_min_m = 1; spec.d_max_m = 2; spec.seed = 12;
  IceProperties ice;
  ice.density_kgpm3 = 910;
  ice.thickness_m = {Distribution::Kind::Uniform, 0.3, 0.2, 0.15, 1.0};   // 0.1 .. 0.5, clamped at 0.15
  ice.flexural_strength_Pa = {Distribution::Kind::LogNormal, 5e5, 0.2};
  ice.breakable_length_ratio = 20;   // breakable when area (2.4 m^2 here) > 20 h^2, i.e. h < 0.346 m
  FluidProperties fluid;
  fluid.density_kgpm3 = 1020;
  fluid.ice_initial_velocity_mps = {0.1, -0.2, 0};
  const IceFieldResult r = generateIceField(spec, ice, fluid, TankSpec{50, 12, 3, true});
  REQUIRE(r.floes.size() == 100u);
  int breakable = 0;
  for (std::size_t i = 0; i < r.floes.size(); ++i) {
    const FloeSpec& f = r.floes[i];
    const icefield::FloeProperties p = icefield::drawFloeProperties(ice, spec.seed, i);
    CHECK(f.thickness_m == p.thickness_m);
    CHECK(f.sigma_f_Pa == p.sigma_f_Pa);
    CHECK(f.thickness_m >= 0.15);
    CHECK(f.thickness_m <= 0.5);
    CHECK(f.density_kgpm3 == 910);
    CHECK(f.center_z_m == Approx(f.thickness_m * (0.5 - 910.0 / 1020.0)));
    CHECK(f.velocity_mps == fluid.ice_initial_velocity_mps);
    const bool expected = test::shoelaceArea(f.outline_world_m) > 20 * f.thickness_m * f.thickness_m;
    CHECK(((f.flags & kFloeBreakable) != 0) == expected);
    breakable += expected;
  }
  CHECK(breakable > 10);    // both kinds occur
  CHECK(breakable < 90);
  ice.breakable = false;
  for (const FloeSpec& f : generateIceField(spec, ice, fluid, TankSpec{50, 12, 3, true}).floes)
    CHECK((f.flags & kFloeBreakable) == 0u);
}
