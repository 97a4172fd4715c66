#pragma once
// Floe size laws of the size-distributed and dense fields (docs/icefield.md, "Size laws"). The size d of a
// floe is the side of the square of the same area (the paper's d_x d_y area with d_x = d_y), so a list of
// sizes fixes the ice area: sum of d^2.
#include "kernels/types/scenario.hpp"
#include "kernels/random.hpp"

#include <vector>

namespace icetank::icefield {

// One size [m] from the spec's law, within [d_min, d_max]:
//  - PowerLaw: pdf p(d) ~ d^-size_exponent on [d_min, d_max] (inverse transform; exponent 1 is log-uniform);
//  - LogNormal: median size_median_m, sigma of ln d size_sigma, truncated to [d_min, d_max] by redrawing
//    (clamped after 64 misses, for a median far outside the bounds).
double sampleFloeSize(const IceFieldSpec& spec, CounterRng& rng);

// Sizes [m] whose squares add up to target_area_m2, largest first. Draw i uses its own counter-based stream
// (seed, IceField, stream_step, i), so the list is the same at any thread count. The last size is cut so
// that the sum is exact; if the cut would take it below d_min it is dropped (the deficit is < d_min^2).
std::vector<double> drawFloeSizes(const IceFieldSpec& spec, double target_area_m2, std::uint64_t stream_step);

// Mean of d^2 [m^2] under the spec's law (exact for the power law, by quadrature for the lognormal): the
// expected floe count of a field is target area / meanSquaredSize.
double meanSquaredSize(const IceFieldSpec& spec);

}  // namespace icetank::icefield
