#include "scenarios/icefield/property_distributions.hpp"

#include <algorithm>
#include <cmath>

namespace icetank::icefield {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
// A thickness or strength must stay positive whatever the law's tail: draws are floored at this fraction
// of the distribution's value (a normal law with no lower bound could otherwise give h <= 0).
constexpr double kPositiveFloorFraction = 1e-3;
}  // namespace

double standardNormal(CounterRng& rng) {
  const double u1 = 1.0 - rng.uniform();   // (0, 1]: log stays finite
  const double u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

double sampleDistribution(const Distribution& d, CounterRng& rng) {
  double x = d.value;
  switch (d.kind) {
    case Distribution::Kind::Constant: break;
    case Distribution::Kind::Normal: x = d.value + d.spread * standardNormal(rng); break;
    case Distribution::Kind::LogNormal: x = d.value * std::exp(d.spread * standardNormal(rng)); break;
    case Distribution::Kind::Uniform: x = d.value + d.spread * rng.uniform(-1.0, 1.0); break;
  }
  return std::clamp(x, d.min, d.max);
}

double distributionMean(const Distribution& d) {
  switch (d.kind) {
    case Distribution::Kind::LogNormal: return d.value * std::exp(0.5 * d.spread * d.spread);
    default: return d.value;
  }
}

double distributionStdDev(const Distribution& d) {
  switch (d.kind) {
    case Distribution::Kind::Constant: return 0;
    case Distribution::Kind::Normal: return d.spread;
    case Distribution::Kind::LogNormal: {
      const double s2 = d.spread * d.spread;
      return d.value * std::exp(0.5 * s2) * std::sqrt(std::exp(s2) - 1.0);
    }
    case Distribution::Kind::Uniform: return d.spread / std::sqrt(3.0);
  }
  return 0;
}

FloeProperties drawFloeProperties(const IceProperties& ice, std::uint64_t seed, std::uint64_t floe_index) {
  CounterRng rng(seed, RandomStream::IceProperties, 0, floe_index);
  FloeProperties p;
  p.thickness_m = std::max(sampleDistribution(ice.thickness_m, rng), kPositiveFloorFraction * ice.thickness_m.value);
  p.sigma_f_Pa = std::max(sampleDistribution(ice.flexural_strength_Pa, rng),
                          kPositiveFloorFraction * ice.flexural_strength_Pa.value);
  p.sigma_c_Pa = std::max(sampleDistribution(ice.compressive_strength_Pa, rng),
                          kPositiveFloorFraction * ice.compressive_strength_Pa.value);
  return p;
}

}  // namespace icetank::icefield
