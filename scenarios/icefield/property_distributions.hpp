#pragma once
// Per-floe ice properties drawn from the scenario's distributions (kernels/types/scenario.hpp, Distribution): the
// paper's floes are all alike (Sec. 7 names it as a limitation); here thickness, flexural and compressive
// strength may each be constant, normal, lognormal or uniform, clamped to bounds.
#include "kernels/types/scenario.hpp"
#include "kernels/random.hpp"

namespace icetank::icefield {

// A standard normal draw (Box-Muller with two uniforms; the second variate is discarded so that each draw
// uses a fixed number of counter steps).
double standardNormal(CounterRng& rng);

// One draw from `d`, clamped to [d.min, d.max]:
//  Constant: value; Normal: value + spread * N(0, 1); LogNormal: value * exp(spread * N(0, 1)) (value is the
//  median); Uniform: value + spread * U(-1, 1) (spread is the half width).
double sampleDistribution(const Distribution& d, CounterRng& rng);

// Mean and standard deviation of the unclamped law (the oracle of the sampling tests and of `docs`).
double distributionMean(const Distribution& d);
double distributionStdDev(const Distribution& d);

// The properties of one floe, from its own stream (seed, IceProperties, 0, floe_index): thickness [m],
// flexural and compressive strength [Pa]. Same values at any thread count.
struct FloeProperties {
  double thickness_m = 1;
  double sigma_f_Pa = 5e5;
  double sigma_c_Pa = 2e6;
};
FloeProperties drawFloeProperties(const IceProperties& ice, std::uint64_t seed, std::uint64_t floe_index);

}  // namespace icetank::icefield
