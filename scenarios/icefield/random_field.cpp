// The paper's randomly-distributed ice field (Metrikin 2014, Sec. 4.3.2 and Fig. 14): floes are placed one
// by one, largest size class first; each candidate is dropped at random places until it fits, grown by
// bisection (Algorithm 3), jiggled N_trials times to find a place where it can grow more, and the last floe
// is cut down so that the target concentration is met exactly.
//
// Interpretations (docs/icefield.md, "Paper algorithm"):
//  - Fig. 14 creates the candidate polygon once per size class; we draw a new one after every placed floe,
//    otherwise a polygonal field would repeat one shape per class (Fig. 15 shows varied shapes).
//  - The "safety" margins of thickness b lie outside the field rectangle (Fig. 11), so "does not intersect
//    a margin" is "lies strictly inside the rectangle": a convex floe whose reference point is inside the
//    rectangle cannot jump over a band.
//  - Intersection tests go through a uniform grid of floe boxes and the exact SAT test (convex_polygon.hpp)
//    instead of Boost.Geometry over all floes; boxes first, as in the paper.
#include "scenarios/icefield/generators.hpp"

#include "kernels/random.hpp"
#include "scenarios/icefield/candidate_polygon.hpp"
#include "scenarios/icefield/spatial_grid.hpp"
#include "kernels/math/constants.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace icetank::icefield {

namespace {

constexpr double kSmallestCorrectedFloe_m2 = 1e-4;   // Fig. 14: a corrected last floe below this is dropped

// Placement state: the placed floes, their grid, and the candidate being placed.
class Packer {
 public:
  Packer(const IceFieldSpec& spec, GeneratedField& out, double cell_m)
      : region_(fieldRegion(spec)), out_(out), grid_(region_, cell_m) {}

  // Transforms the local candidate by per-axis scale d, rotation alpha and translation loc into `work_`
  // (the paper's r <- (r_x d_x cos a - r_y d_y sin a + loc_x, r_x d_x sin a + r_y d_y cos a + loc_y)).
  void pose(const Eigen::Vector2d* local, int n, const Eigen::Vector2d& loc, double alpha, const Eigen::Vector2d& d) {
    const double c = std::cos(alpha), s = std::sin(alpha);
    for (int k = 0; k < n; ++k) {
      const double x = local[k].x() * d.x(), y = local[k].y() * d.y();
      work_[k] = Eigen::Vector2d(x * c - y * s + loc.x(), x * s + y * c + loc.y());
    }
    n_ = n;
  }

  // True when the posed candidate touches a margin (leaves the rectangle) or any placed floe.
  bool blocked() const {
    const Aabb2 box = boundsOf(work_, n_);
    if (!boxStrictlyInside(box, region_)) return true;
    const FlatPolygons& placed = out_.polygons;
    return grid_.anyOverlap(box, [&](std::uint32_t id) {
      return convexPolygonsOverlap(work_, n_, placed.data(id), placed.count(id));
    });
  }

  // Algorithm 3: bisection on the per-axis scale between (1, 1) and d_max / d_min, N_expand steps.
  Eigen::Vector2d expand(const Eigen::Vector2d* local, int n, const Eigen::Vector2d& loc, double alpha,
                         const Eigen::Vector2d& d_high_start, int n_expand) {
    Eigen::Vector2d lo(1, 1), hi = d_high_start;
    for (int i = 0; i < n_expand; ++i) {
      const Eigen::Vector2d test = 0.5 * (lo + hi);
      pose(local, n, loc, alpha, test);
      if (blocked())
        hi = test;
      else
        lo = test;
    }
    return lo;
  }

  void place(const Eigen::Vector2d* local, int n, const Eigen::Vector2d& loc, double alpha, const Eigen::Vector2d& d,
             const Eigen::Vector2d& nominal_m) {
    pose(local, n, loc, alpha, d);
    const std::int64_t id = out_.polygons.add(work_, n);
    grid_.insert(static_cast<std::uint32_t>(id), boundsOf(work_, n));
    out_.nominal_size_m.push_back(nominal_m);
  }

  const Aabb2& region() const { return region_; }

 private:
  Aabb2 region_;
  GeneratedField& out_;
  UniformBoxGrid grid_;
  Eigen::Vector2d work_[kMaxCandidateVertices];
  int n_ = 0;
};

}  // namespace

GeneratedField generateRandomField(const IceFieldSpec& spec) {
  GeneratedField out;
  const Eigen::Vector2d d_min(spec.d_min_m, spec.d_min_m), d_max(spec.d_max_m, spec.d_max_m);
  // Cells of the largest floe size: a query then visits a handful of cells and floes.
  Packer packer(spec, out, spec.d_max_m);
  const Aabb2& region = packer.region();
  const double target_area_m2 = spec.concentration * region.area();
  if (spec.concentration > 0.8)
    out.notes.push_back("target concentration above 0.8: the paper's algorithm rarely gets there (Sec. 4.3.2); "
                        "the dense generator reaches 0.95 and more");

  // One sequential stream: the algorithm is serial, so the draws follow its order, whatever the threads.
  CounterRng rng(spec.seed, RandomStream::IceField, 0, 0);
  const int capacity = candidateCapacity(spec.shape, spec.n_ver);
  std::vector<Eigen::Vector2d> candidate(static_cast<std::size_t>(capacity));
  double total_area_m2 = 0;
  bool finished = false;

  for (int i = 1; i <= spec.n_size && !finished; ++i) {
    const SizeInterval cur = correctNarrowness(sizeSubInterval(d_min, d_max, spec.n_size, i), spec.d_lim);
    const Eigen::Vector2d d_high = cur.d_max_m.cwiseQuotient(cur.d_min_m);
    const double candidate_area_m2 = cur.d_min_m.x() * cur.d_min_m.y();   // by construction (Sec. 4.3.2)
    const double j_pos_m = std::max(cur.d_min_m.x(), cur.d_min_m.y()) * spec.j_pos;
    const double j_rot_rad = kPi * spec.j_rot;
    int n = makeCandidatePolygon(spec.shape, spec.n_ver, spec.t_m, cur.d_min_m, rng, candidate.data());

    int fails = 0;   // consecutive failed placements (the paper's j, reset to 1 on success)
    while (fails < spec.n_fails) {
      const Eigen::Vector2d loc(rng.uniform(region.x_min, region.x_max), rng.uniform(region.y_min, region.y_max));
      const double alpha = rng.uniform(0.0, kPi);
      packer.pose(candidate.data(), n, loc, alpha, Eigen::Vector2d(1, 1));
      if (packer.blocked()) {
        ++fails;
        continue;
      }
      fails = 0;
      Eigen::Vector2d best_loc = loc;
      double best_alpha = alpha;
      Eigen::Vector2d best_d = packer.expand(candidate.data(), n, loc, alpha, d_high, spec.n_expand);
      // The trials loop: small moves and turns about the first place, keep the one that grows most.
      for (int k = 0; k < spec.n_trials; ++k) {
        const Eigen::Vector2d trial_loc =
            loc + Eigen::Vector2d(rng.uniform(-j_pos_m, j_pos_m), rng.uniform(-j_pos_m, j_pos_m));
        const double trial_alpha = alpha + rng.uniform(-j_rot_rad, j_rot_rad);
        packer.pose(candidate.data(), n, trial_loc, trial_alpha, Eigen::Vector2d(1, 1));
        if (packer.blocked()) continue;
        const Eigen::Vector2d trial_d = packer.expand(candidate.data(), n, trial_loc, trial_alpha, d_high, spec.n_expand);
        if (trial_d.squaredNorm() > best_d.squaredNorm()) {
          best_loc = trial_loc;
          best_alpha = trial_alpha;
          best_d = trial_d;
        }
      }
      const double floe_area_m2 = candidate_area_m2 * best_d.x() * best_d.y();
      if (total_area_m2 + floe_area_m2 > target_area_m2) {
        // Area correction of the last floe: shrink it to what the target still needs (Fig. 14).
        const double corrected_m2 = target_area_m2 - total_area_m2;
        if (corrected_m2 > kSmallestCorrectedFloe_m2) {
          best_d *= std::sqrt(corrected_m2 / floe_area_m2);
          packer.place(candidate.data(), n, best_loc, best_alpha, best_d, cur.d_min_m.cwiseProduct(best_d));
          total_area_m2 += corrected_m2;
        }
        out.target_reached = true;
        finished = true;
        break;
      }
      packer.place(candidate.data(), n, best_loc, best_alpha, best_d, cur.d_min_m.cwiseProduct(best_d));
      total_area_m2 += floe_area_m2;
      n = makeCandidatePolygon(spec.shape, spec.n_ver, spec.t_m, cur.d_min_m, rng, candidate.data());
    }
  }
  if (!out.target_reached) {
    std::ostringstream msg;
    msg << "random field: target concentration " << spec.concentration << " not reached after " << spec.n_size
        << " size classes of " << spec.n_fails << " consecutive failed placements; achieved "
        << total_area_m2 / region.area();
    out.notes.push_back(msg.str());
  }
  return out;
}

}  // namespace icetank::icefield
