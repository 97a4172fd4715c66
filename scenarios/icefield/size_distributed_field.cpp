// Size-distributed ice field (named but not described in Metrikin 2014, Sec. 4.3; definition in
// docs/icefield.md, "Size-distributed field"):
//  1. sizes d are drawn from the spec's law (power law or lognormal on [d_min, d_max]) until the sum of d^2
//     equals the target ice area c A (the last one cut to fit), and sorted largest first;
//  2. each floe (a d x d square, or a Fig. 13 polygon of area d^2) is dropped at a uniform random place and
//     turn, up to N_fails times, tested against the placed floes through the uniform grid + SAT;
//  3. a floe that finds no place is shrunk by 10 % and tried again, down to d_min; below that it is dropped
//     and the achieved concentration falls short of the target (reported).
// Placement is sequential (each floe depends on all before it); every floe has its own counter-based stream,
// so the result depends only on the seed.
#include "scenarios/icefield/generators.hpp"

#include "kernels/random.hpp"
#include "scenarios/icefield/candidate_polygon.hpp"
#include "scenarios/icefield/size_distribution.hpp"
#include "scenarios/icefield/spatial_grid.hpp"
#include "kernels/math/constants.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace icetank::icefield {

namespace {
constexpr double kShrinkFactor = 0.9;   // per failed size level
}  // namespace

GeneratedField generateSizeDistributedField(const IceFieldSpec& spec) {
  GeneratedField out;
  const Aabb2 region = fieldRegion(spec);
  const double target_m2 = spec.concentration * region.area();
  const std::vector<double> sizes = drawFloeSizes(spec, target_m2, 2);
  UniformBoxGrid grid(region, spec.d_max_m);

  Eigen::Vector2d local[kMaxCandidateVertices], work[kMaxCandidateVertices];
  const auto blocked = [&](int n) {
    const Aabb2 box = boundsOf(work, n);
    if (!boxStrictlyInside(box, region)) return true;
    return grid.anyOverlap(box, [&](std::uint32_t id) {
      return convexPolygonsOverlap(work, n, out.polygons.data(id), out.polygons.count(id));
    });
  };

  std::int64_t shrunk = 0, dropped = 0;
  double placed_m2 = 0;
  for (std::size_t f = 0; f < sizes.size(); ++f) {
    CounterRng rng(spec.seed, RandomStream::IceField, 3, f);
    const int n = makeCandidatePolygon(spec.shape, spec.n_ver, spec.t_m, Eigen::Vector2d(1, 1), rng, local);
    bool placed = false;
    for (double d = sizes[f]; d >= spec.d_min_m * (1 - 1e-12) && !placed; d *= kShrinkFactor) {
      for (int attempt = 0; attempt < spec.n_fails && !placed; ++attempt) {
        const Eigen::Vector2d loc(rng.uniform(region.x_min, region.x_max), rng.uniform(region.y_min, region.y_max));
        const double alpha = rng.uniform(0.0, kPi);
        const double c = std::cos(alpha) * d, s = std::sin(alpha) * d;
        for (int k = 0; k < n; ++k)
          work[k] = Eigen::Vector2d(local[k].x() * c - local[k].y() * s + loc.x(),
                                    local[k].x() * s + local[k].y() * c + loc.y());
        if (blocked(n)) continue;
        const std::int64_t id = out.polygons.add(work, n);
        grid.insert(static_cast<std::uint32_t>(id), boundsOf(work, n));
        out.nominal_size_m.emplace_back(d, d);
        placed_m2 += d * d;
        placed = true;
        if (d < sizes[f]) ++shrunk;
      }
    }
    if (!placed) ++dropped;
  }
  out.target_reached = placed_m2 >= target_m2 - 1e-3 * region.area();
  if (shrunk > 0 || dropped > 0) {
    std::ostringstream msg;
    msg << "size-distributed field: " << shrunk << " of " << sizes.size() << " floes shrunk and " << dropped
        << " dropped for lack of room; achieved concentration " << placed_m2 / region.area() << " of "
        << spec.concentration;
    out.notes.push_back(msg.str());
  }
  return out;
}

}  // namespace icetank::icefield
