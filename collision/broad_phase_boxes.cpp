// The enlarged boxes of the broad phase (collision/broad_phase.hpp, docs/collision.md "Enlarged boxes"):
// the refresh of the floes that may have left their boxes, the in-place update of their cell entries, and
// the kept pairs merged with the refreshed floes' new ones. The grid and the full rebuild are in
// collision/broad_phase.cpp.
#include "collision/broad_phase.hpp"

#include "collision/detail/broad_phase_kernels.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace icetank {

using namespace broad_phase_detail;

std::int64_t BroadPhase::refreshBoxes(const World& world, bool all) {
  const FloeBuffers& f = world.floes;
  const Index n = f.size();
  if (all) {
    growView(box_lo_, n, "icetank::broad_phase::box_lo");
    growView(box_hi_, n, "icetank::broad_phase::box_hi");
    growView(ref_position_m_, n, "icetank::broad_phase::ref_position");
    growView(ref_orientation_, n, "icetank::broad_phase::ref_orientation");
    growView(refreshed_, n, "icetank::broad_phase::refreshed");
  }
  const auto pos = f.position_m;
  const auto radius = f.bounding_radius_m;
  const auto ori = f.orientation;
  const auto voff = f.vertex_offset;
  const auto verts = f.vertices_m;
  const auto thick = f.thickness_m;
  const auto lo = box_lo_, hi = box_hi_, ref_p = ref_position_m_;
  const auto ref_q = ref_orientation_;
  const auto refreshed = refreshed_;
  // A box is the AABB grown by the margin (the motion it allows) and by the contact-breaking reach.
  const double margin = margin_m_, growth = margin_m_ + kBoxReach_m;
  // 1. Which floes may have left their boxes: a branch-free pass over the poses (most floes stay).
  const std::int64_t count = parallelReduceOrdered(
      "icetank::broad_phase::refresh_test", n, std::int64_t{0},
      [=](Index b, Index e) {
        std::int64_t c = 0;
        for (Index i = b; i < e; ++i) {
          bool leave = true;
          if (!all) {
            // Farthest any point of the floe can be from where it was when its box was made: a + b with
            // a = |p - p0|, b = 2 |q - q0| r (header comment; q and -q are the same rotation). Tested without
            // square roots as 2 (a^2 + b^2) <= limit^2, which implies a + b <= limit (it refreshes up to
            // sqrt 2 early when both terms are alike). The box corners are rounded at the scale of |p| + r
            // (|px| + |py| + |pz| bounds its largest coordinate): the limit is that much below the margin, so
            // that a kept box contains the floe in floating point too.
            double a2 = 0, d_minus = 0, d_plus = 0, p_abs = 0;
            for (int k = 0; k < 3; ++k) {
              const double d = pos(i, k) - ref_p(i, k);
              a2 += d * d;
              p_abs += std::abs(pos(i, k));
            }
            for (int k = 0; k < 4; ++k) {
              const double m = ori(i, k) - ref_q(i, k), p = ori(i, k) + ref_q(i, k);
              d_minus += m * m;
              d_plus += p * p;
            }
            const double r = radius(i);
            const double b2 = 4.0 * (d_minus < d_plus ? d_minus : d_plus) * r * r;
            const double limit_m = margin - 1e-12 * (p_abs + r);
            leave = !(limit_m > 0 && 2.0 * (a2 + b2) <= limit_m * limit_m);
          }
          refreshed(i) = leave ? 1 : 0;
          c += leave ? 1 : 0;
        }
        return c;
      },
      [](std::int64_t a, std::int64_t b) { return a + b; });
  // 2. Their new boxes and reference poses.
  if (count == 0) return 0;
  parallelFor("icetank::broad_phase::refresh_boxes", n, [=](Index i) {
    if (!refreshed(i)) return;
    const Eigen::Quaterniond q = loadQuat(ori, i);
    const Eigen::Vector3d p = load3(pos, i);
    Eigen::Vector3d box_lo, box_hi;
    floeAabb(q, p, thick(i), verts, voff(i), voff(i + 1), box_lo, box_hi);
    store3(lo, i, box_lo.array() - growth);
    store3(hi, i, box_hi.array() + growth);
    store3(ref_p, i, p);
    storeQuat(ref_q, i, q);
  });
  return count;
}

double BroadPhase::boxGrowth_m() const { return margin_m_ + kBoxReach_m; }

double BroadPhase::meanBoxExtent_m(std::int64_t n) const {
  if (n == 0) return 0;
  const auto lo = box_lo_, hi = box_hi_;
  const double sum = parallelReduceOrdered(
      "icetank::broad_phase::box_extent", n, 0.0,
      [=](Index b, Index e) {
        double s = 0;
        for (Index i = b; i < e; ++i) s += std::max(hi(i, 0) - lo(i, 0), hi(i, 1) - lo(i, 1));
        return s;
      },
      [](double a, double b) { return a + b; });
  return sum / static_cast<double>(n);
}

bool BroadPhase::updateCellsInPlace() {
  // The refreshed floes of the grid, ascending (count, scan, fill over fixed blocks).
  const Index n = n_floes_;
  constexpr Index kBlock = 4096;
  const Index n_blocks = (n + kBlock - 1) / kBlock;
  growView(fresh_counts_, n_blocks + 1, "icetank::broad_phase::refreshed_counts");
  const auto counts = fresh_counts_;
  const auto refreshed = refreshed_;
  const auto is_big = is_big_;
  parallelForBlocks("icetank::broad_phase::refreshed_count", n, kBlock, [=](Index b, Index e) {
    std::int64_t c = 0;
    for (Index i = b; i < e; ++i) c += refreshed(i) && !is_big(i) ? 1 : 0;
    counts(b / kBlock) = c;
  });
  n_refreshed_small_ = exclusiveScanInPlace(counts.data(), n_blocks);
  n_refreshed_in_grid_ = n_refreshed_small_;
  growView(refreshed_small_, n_refreshed_small_, "icetank::broad_phase::refreshed_small");
  const auto list = refreshed_small_;
  parallelForBlocks("icetank::broad_phase::refreshed_fill", n, kBlock, [=](Index b, Index e) {
    std::int64_t w = counts(b / kBlock);
    for (Index i = b; i < e; ++i)
      if (refreshed(i) && !is_big(i)) list(w++) = static_cast<std::uint32_t>(i);
  });

  // Each one stays in the cell it was sorted into while its centre is within the drift allowance of that
  // cell and its box within the grid's reach: then only its entry's float box changes. Else it leaves the
  // grid and is handled as a big floe (queried every call) until the grid is rebuilt.
  const double drift_m = 0.5 * grid_.cell_m;
  const double ox = grid_.origin_x, oy = grid_.origin_y, h = grid_.cell_m, max_small = grid_.max_small_m;
  const std::int64_t nx = grid_.nx;
  const auto lo = box_lo_, hi = box_hi_;
  const auto cell_of = floe_cell_;
  const auto entry_of = entry_of_;
  const auto entries = grid_.entries;
  const std::int64_t strays = parallelReduceOrdered(
      "icetank::broad_phase::cells_in_place", n_refreshed_small_, std::int64_t{0},
      [=](Index b, Index e) {
        std::int64_t out = 0;
        for (Index k = b; k < e; ++k) {
          const std::uint32_t i = list(k);
          const double cx = 0.5 * (lo(i, 0) + hi(i, 0)), cy = 0.5 * (lo(i, 1) + hi(i, 1));
          const auto key = static_cast<std::int64_t>(cell_of(i));
          const double x0 = ox + static_cast<double>(key % nx) * h, y0 = oy + static_cast<double>(key / nx) * h;
          const bool inside =
              cx >= x0 - drift_m && cx <= x0 + h + drift_m && cy >= y0 - drift_m && cy <= y0 + h + drift_m;
          const bool fits = hi(i, 0) - lo(i, 0) <= max_small && hi(i, 1) - lo(i, 1) <= max_small;
          CellEntry& c = entries(entry_of(i));
          if (inside && fits) {
            c = makeEntry(c.cell, i, lo, hi);
          } else {   // an empty float box: no query passes it
            c.min_x = c.min_y = std::numeric_limits<float>::infinity();
            c.max_x = c.max_y = -std::numeric_limits<float>::infinity();
            ++out;
          }
        }
        return out;
      },
      [](std::int64_t a, std::int64_t b) { return a + b; });
  if (strays == 0) {
    grid_.drift_m = drift_m;
    return true;
  }
  // Few big floes and strays are queried on the host every call, and against each other pairwise: past a
  // few hundred, rebuilding the grid is cheaper.
  if (static_cast<std::int64_t>(big_.size()) + strays > 256 + n / 4096) return false;
  std::vector<std::uint32_t> leaving;
  for (Index k = 0; k < n_refreshed_small_; ++k) {
    const CellEntry& c = entries(entry_of(list(k)));
    if (c.min_x > c.max_x) leaving.push_back(list(k));
  }
  for (std::uint32_t i : leaving) is_big(i) = 1;
  std::vector<std::uint32_t> big(big_.size() + leaving.size());
  std::merge(big_.begin(), big_.end(), leaving.begin(), leaving.end(), big.begin());
  big_.swap(big);
  // Drop them from the query list (they are big now).
  Index w = 0;
  for (Index k = 0; k < n_refreshed_small_; ++k)
    if (!is_big(list(k))) list(w++) = list(k);
  n_refreshed_small_ = w;
  grid_.drift_m = drift_m;
  return true;
}

std::int64_t BroadPhase::updateFloeFloePairs() {
  // 1. The refreshed floes' pairs with the grid's floes: each pair once (two refreshed floes: by the lower
  //    index; a refreshed and a kept floe: by the refreshed one), count -> scan -> fill, then sorted.
  const Grid g = grid();
  const auto refreshed = refreshed_;
  const auto list = refreshed_small_;
  const Index m = n_refreshed_small_;
  constexpr Index kBlock = 256;
  const Index n_blocks = (m + kBlock - 1) / kBlock;
  growView(fresh_counts_, n_blocks + 1, "icetank::broad_phase::fresh_counts");
  const auto counts = fresh_counts_;
  const auto query = [g, refreshed](std::uint32_t i, const auto& emit) {
    queryGrid(g, load3(g.lo, i), load3(g.hi, i), [&](std::uint32_t j) {
      if (j == i || (refreshed(j) && j < i)) return;
      emit(i < j ? BodyPair{floeHandle(i), floeHandle(j)} : BodyPair{floeHandle(j), floeHandle(i)});
    });
  };
  parallelForBlocks("icetank::broad_phase::fresh_count", m, kBlock, [=](Index b, Index e) {
    std::int64_t c = 0;
    for (Index k = b; k < e; ++k) query(list(k), [&](const BodyPair&) { ++c; });
    counts(b / kBlock) = c;
  });
  const std::int64_t n_fresh = exclusiveScanInPlace(counts.data(), n_blocks);
  growPairs(fresh_, n_fresh, "icetank::broad_phase::fresh");
  const auto fresh = fresh_;
  parallelForBlocks("icetank::broad_phase::fresh_fill", m, kBlock, [=](Index b, Index e) {
    std::int64_t w = counts(b / kBlock);
    for (Index k = b; k < e; ++k) query(list(k), [&](const BodyPair& p) { fresh(w++) = p; });
  });
  parallelSort("icetank::broad_phase::fresh_sort", fresh.data(), fresh.data() + n_fresh,
               [](const BodyPair& x, const BodyPair& y) { return x < y; });

  // 2. Merged with the last call's pairs of two kept floes (the sets are disjoint: a new pair has a
  //    refreshed floe, a kept one has none).
  const auto keep = [refreshed](const BodyPair& p) { return !refreshed(p.a) && !refreshed(p.b); };
  const std::int64_t total =
      mergeSortedPairs(main_, n_main_, false, keep, fresh.data(), n_fresh, main_next_, kept_counts_, fresh_begin_);
  std::swap(main_, main_next_);
  return total;
}

}  // namespace icetank
