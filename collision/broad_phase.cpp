#include "collision/broad_phase.hpp"

#include "collision/detail/sat.hpp"
#include "kernels/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace icetank {

namespace {

// Every box reaches this far beyond the AABB on top of the margin: twice the narrow phase's contact-breaking
// distance (Metrikin Sec. 5.1: pieces less than kContactBreaking_m apart are in contact), so that every pair
// the narrow phase can make a contact of is passed on, with room for the rounding of the box corners. Without
// it, a pair whose AABBs are 0 < gap <= 1e-10 m apart (a piece just broken off level ice, at its crack) was
// dropped here while the narrow phase would have kept it.
constexpr double kBoxReach_m = 2.0 * collision_detail::kContactBreaking_m;

// Floes per chunk of the pair search: each chunk writes its pairs into its own slot (one pass of queries,
// no count pass), and the slots are compacted in chunk order.
constexpr Index kFloesPerChunk = 1024;
// Slot size (nextSlotCapacity, kernels/buffer.hpp): the previous call's largest chunk count * 1.25 plus
// kPairSlotSlack pairs; the first call guesses kFirstPairsPerFloe per floe (a packed field has about 3: six
// neighbours, half of them with a higher index).
constexpr std::int64_t kPairSlotSlack = 64;
constexpr std::int64_t kFirstPairsPerFloe = 4;

// Grows a pair View on the host between launches to at least n (geometric: a settled field does not
// reallocate); contents are not kept (each call rewrites them).
void growPairs(Buffer<BodyPair>& v, std::int64_t n, const char* label) {
  if (static_cast<std::int64_t>(v.extent(0)) >= n) return;
  v = Buffer<BodyPair>();  // free first
  v = Buffer<BodyPair>(Kokkos::view_alloc(std::string(label), Kokkos::WithoutInitializing),
                       static_cast<std::size_t>(n + n / 4 + 64));
}

struct Bounds2 {
  double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300;
};

ICETANK_KERNEL inline bool overlaps(const Eigen::Vector3d& alo, const Eigen::Vector3d& ahi, const Eigen::Vector3d& blo,
                     const Eigen::Vector3d& bhi) {
  // Inclusive: touching boxes are candidates (zero collision margin, Metrikin Sec. 5.1).
  return alo.x() <= bhi.x() && blo.x() <= ahi.x() && alo.y() <= bhi.y() && blo.y() <= ahi.y() &&
         alo.z() <= bhi.z() && blo.z() <= ahi.z();
}

// Outward rounding to float: the float box contains the double box, so a float test never misses a pair.
// The conversion errs by at most half a float ulp (|f| 2^-24); moving by |f| 2^-22 (rounded, still more than
// 1.5 ulp) plus the smallest normal float covers it without a branch.
ICETANK_KERNEL inline float floatBelow(double x) {
  const auto f = static_cast<float>(x);
  return f - (std::abs(f) * 2.384185791015625e-7f + std::numeric_limits<float>::min());
}
ICETANK_KERNEL inline float floatAbove(double x) {
  const auto f = static_cast<float>(x);
  return f + (std::abs(f) * 2.384185791015625e-7f + std::numeric_limits<float>::min());
}

// Pairs of one floe are found in cell order; a short insertion sort puts them in b order.
ICETANK_KERNEL void sortSegment(BodyPair* p, std::int64_t n) {
  for (std::int64_t i = 1; i < n; ++i) {
    const BodyPair x = p[i];
    std::int64_t j = i - 1;
    while (j >= 0 && x.b < p[j].b) {
      p[j + 1] = p[j];
      --j;
    }
    p[j + 1] = x;
  }
}

// Grows a View that is rebuilt every call to hold n items (contents not kept): geometric, so a field that
// wanders in size settles.
template <class V>
void growView(V& v, std::int64_t n, const char* label) {
  if (static_cast<std::int64_t>(v.extent(0)) >= n) return;
  v = V();   // free first
  v = V(Kokkos::view_alloc(std::string(label), Kokkos::WithoutInitializing), static_cast<std::size_t>(n + n / 16 + 16));
}

// Index of the first of the sorted pairs p[0, n) not below `key` (std::lower_bound, written out as the grid's
// bisection is).
ICETANK_KERNEL inline std::int64_t firstNotBelow(const BodyPair* p, std::int64_t n, const BodyPair& key) {
  std::int64_t b = 0, len = n;
  while (len > 0) {
    const std::int64_t half = len / 2;
    if (p[b + half] < key) {
      b += half + 1;
      len -= half + 1;
    } else {
      len = half;
    }
  }
  return b;
}

// Merges the sorted pairs old[0, n_old) that `keep` accepts (all of them if keep_all) with the sorted
// pairs add[0, n_add), no pair in both, into `out` (grown as needed); returns the count. In parallel per
// chunk of `old`: chunk c takes the added pairs from its first pair's key up to the next chunk's, so that its
// output offset is its kept count's scan plus that range's start. `add` is a host pointer (extra_ is a host
// vector): a device build would copy it to a View first.
template <class Keep>
std::int64_t mergeSortedPairs(const Buffer<BodyPair>& old, std::int64_t n_old, bool keep_all, const Keep& keep,
                              const BodyPair* add, std::int64_t n_add, Buffer<BodyPair>& out,
                              Buffer<std::int64_t>& kept_counts, Buffer<std::int64_t>& add_begin) {
  constexpr std::int64_t kPairsPerChunk = 8192;
  const std::int64_t n_chunks = std::max<std::int64_t>(1, (n_old + kPairsPerChunk - 1) / kPairsPerChunk);
  growView(kept_counts, n_chunks + 1, "icetank::broad_phase::kept_counts");
  growView(add_begin, n_chunks + 1, "icetank::broad_phase::add_begin");
  const auto kept = kept_counts, begin = add_begin;
  // Blocks of chunks, one chunk each (parallelForBlocks has no inline cut-off on the block count).
  parallelForBlocks("icetank::broad_phase::merge_count", n_chunks, 1, [=](Index c, Index) {
    const std::int64_t b = c * kPairsPerChunk, e = std::min(b + kPairsPerChunk, n_old);
    std::int64_t k = e - b;
    if (!keep_all) {
      k = 0;
      for (std::int64_t t = b; t < e; ++t) k += keep(old(t)) ? 1 : 0;
    }
    kept(c) = k;
    begin(c) = c == 0 ? 0 : firstNotBelow(add, n_add, old(b));
  });
  begin(n_chunks) = n_add;
  const std::int64_t total = exclusiveScanInPlace(kept.data(), n_chunks) + n_add;
  growPairs(out, total, "icetank::broad_phase::merged_pairs");
  const Buffer<BodyPair> dst = out;
  parallelForBlocks("icetank::broad_phase::merge", n_chunks, 1, [=](Index c, Index) {
    std::int64_t t = c * kPairsPerChunk;
    const std::int64_t e = std::min(t + kPairsPerChunk, n_old);
    std::int64_t u = begin(c);
    const std::int64_t u_end = begin(c + 1);
    std::int64_t w = kept(c) + begin(c);
    while (true) {
      if (!keep_all)
        while (t < e && !keep(old(t))) ++t;
      if (t == e) break;
      if (u < u_end && add[u] < old(t)) {
        dst(w++) = add[u++];
      } else {
        dst(w++) = old(t++);
      }
    }
    while (u < u_end) dst(w++) = add[u++];
  });
  return total;
}

using Grid = BroadPhase::Grid;
using CellEntry = BroadPhase::CellEntry;

// Entries of the cells (x0..x1, iy): one contiguous range [begin, end) of g.entries. Cells of one row are
// consecutive keys, and entries are sorted by key. The sorted table is bisected as std::lower_bound /
// std::upper_bound would, written out for a device build.
ICETANK_KERNEL inline void rowRange(const Grid& g, std::int64_t iy, std::int64_t x0, std::int64_t x1,
                                    std::int64_t& begin, std::int64_t& end) {
  const auto first = static_cast<std::uint64_t>(iy * g.nx + x0), last = static_cast<std::uint64_t>(iy * g.nx + x1);
  if (g.dense) {
    begin = g.cell_begin(first);
    end = g.cell_begin(last + 1);
    return;
  }
  // b: the first key >= first; e: the first key > last, from b.
  std::int64_t b = 0, len = g.n_keys;
  while (len > 0) {
    const std::int64_t half = len / 2;
    if (g.cell_keys(b + half) < first) {
      b += half + 1;
      len -= half + 1;
    } else {
      len = half;
    }
  }
  std::int64_t e = b;
  len = g.n_keys - b;
  while (len > 0) {
    const std::int64_t half = len / 2;
    if (!(last < g.cell_keys(e + half))) {
      e += half + 1;
      len -= half + 1;
    } else {
      len = half;
    }
  }
  begin = g.cell_key_begin(b);
  end = g.cell_key_begin(e);
}

ICETANK_KERNEL inline std::int64_t clampCell(double x, double origin, double inv_h, std::int64_t n) {
  const auto c = static_cast<std::int64_t>(std::floor((x - origin) * inv_h));
  return c < 0 ? 0 : c > n - 1 ? n - 1 : c;   // std::clamp, written out for a device build
}

// Calls emit(j) for every small floe j whose AABB overlaps [qlo, qhi]; cells visited in a fixed order.
template <class Emit>
ICETANK_KERNEL void queryGrid(const Grid& g, const Eigen::Vector3d& qlo, const Eigen::Vector3d& qhi, const Emit& emit) {
  if (g.n_entries == 0) return;
  // Centres of small floes that can overlap the query box lie within half the largest extent of it, and an
  // entry's centre lies within drift_m of its cell.
  const double reach = 0.5 * g.max_small_m + g.drift_m, inv_h = 1.0 / g.cell_m;
  if (qhi.x() + reach < g.origin_x || qhi.y() + reach < g.origin_y) return;
  if (qlo.x() - reach > g.origin_x + static_cast<double>(g.nx) * g.cell_m ||
      qlo.y() - reach > g.origin_y + static_cast<double>(g.ny) * g.cell_m)
    return;
  const std::int64_t x0 = clampCell(qlo.x() - reach, g.origin_x, inv_h, g.nx);
  const std::int64_t x1 = clampCell(qhi.x() + reach, g.origin_x, inv_h, g.nx);
  const std::int64_t y0 = clampCell(qlo.y() - reach, g.origin_y, inv_h, g.ny);
  const std::int64_t y1 = clampCell(qhi.y() + reach, g.origin_y, inv_h, g.ny);
  for (std::int64_t iy = y0; iy <= y1; ++iy) {
    std::int64_t b, e;
    rowRange(g, iy, x0, x1, b, e);
    for (std::int64_t k = b; k < e; ++k) {
      // The entry's own float box first (contiguous, in cell order); the exact test only for survivors.
      const CellEntry& c = g.entries(k);
      if (c.min_x > qhi.x() || qlo.x() > c.max_x || c.min_y > qhi.y() || qlo.y() > c.max_y) continue;
      if (overlaps(qlo, qhi, load3(g.lo, c.floe), load3(g.hi, c.floe))) emit(c.floe);
    }
  }
}

}  // namespace

int levelIceOfBody(const World& world, std::size_t body) {
  for (std::size_t k = 0; k < world.level_ice.size(); ++k)
    if (world.level_ice[k].body == body) return static_cast<int>(k);
  return -1;
}

std::size_t rigidPieceCount(const World& world, std::size_t body) {
  const int li = levelIceOfBody(world, body);
  if (li >= 0) return world.level_ice[static_cast<std::size_t>(li)].convex_pieces_m.size();
  return world.bodies[body].collision_pieces.size();
}

PieceAabb rigidPieceAabb(const World& world, std::size_t body, std::size_t k) {
  PieceAabb box{Eigen::Vector3d::Constant(1e300), Eigen::Vector3d::Constant(-1e300)};
  const int li = levelIceOfBody(world, body);
  if (li >= 0) {
    // Level ice pieces are world-frame polygons extruded down from the top face (rigid_body.hpp).
    const LevelIce& sheet = world.level_ice[static_cast<std::size_t>(li)];
    for (const Eigen::Vector2d& v : sheet.convex_pieces_m[k]) {
      box.min_m = box.min_m.cwiseMin(Eigen::Vector3d(v.x(), v.y(), sheet.top_z_m - sheet.thickness_m));
      box.max_m = box.max_m.cwiseMax(Eigen::Vector3d(v.x(), v.y(), sheet.top_z_m));
    }
    return box;
  }
  const RigidBody& rb = world.bodies[body];
  const Eigen::Matrix3d R = rb.orientation.toRotationMatrix();
  for (const Eigen::Vector3d& v : rb.collision_pieces[k].vertices_m) {
    const Eigen::Vector3d w = rb.position_m + R * v;
    box.min_m = box.min_m.cwiseMin(w);
    box.max_m = box.max_m.cwiseMax(w);
  }
  return box;
}

BroadPhase::Options BroadPhase::optionsFrom(const SimulationSettings& simulation) {
  Options o;
  o.big_floe_factor = simulation.broad_phase_big_floe_factor;
  o.cells_per_extent = simulation.broad_phase_cells_per_extent;
  o.force_sorted_cells = simulation.broad_phase_cell_table == SimulationSettings::CellTable::Sorted;
  o.margin_per_extent = simulation.broad_phase_margin_per_extent;
  return o;
}

void BroadPhase::chooseGrid(const World& world) {
  const Index n = world.floes.size();
  const auto lo = box_lo_;
  const auto hi = box_hi_;
  // Mean xy extent (ordered reduction: the same sum at any thread count), then the big-floe threshold.
  const double sum_extent = parallelReduceOrdered(
      "icetank::broad_phase::mean_extent", n, 0.0,
      [=](Index b, Index e) {
        double s = 0;
        for (Index i = b; i < e; ++i) s += std::max(hi(i, 0) - lo(i, 0), hi(i, 1) - lo(i, 1));
        return s;
      },
      [](double a, double b) { return a + b; });
  const double mean_extent = n > 0 ? sum_extent / static_cast<double>(n) : 1.0;
  const double big_extent = options_.big_floe_factor * mean_extent;
  growView(is_big_, n, "icetank::broad_phase::is_big");
  const auto is_big = is_big_;
  parallelFor("icetank::broad_phase::classify", n, [=](Index i) {
    const double ext = std::max(hi(i, 0) - lo(i, 0), hi(i, 1) - lo(i, 1));
    is_big(i) = ext > big_extent ? 1 : 0;
  });
  big_.clear();
  for (Index i = 0; i < n; ++i)
    if (is_big(i)) big_.push_back(static_cast<std::uint32_t>(i));

  // Centres of all small floes overlapping a box lie within half the largest small extent of it. Cells are a
  // fraction of that extent, so a query's cell range hugs that reach (coarse cells would scan far more
  // floes than can overlap); a query scans each row of its range as one contiguous run of entries.
  const double max_small = parallelReduceOrdered(
      "icetank::broad_phase::max_extent", n, 0.0,
      [=](Index b, Index e) {
        double m = 0;
        for (Index i = b; i < e; ++i)
          if (!is_big(i)) m = std::max(m, std::max(hi(i, 0) - lo(i, 0), hi(i, 1) - lo(i, 1)));
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
  grid_.max_small_m = max_small > 0 ? max_small : 1.0;
  grid_.cell_m = grid_.max_small_m / static_cast<double>(std::max(1, options_.cells_per_extent));

  const Bounds2 bounds = parallelReduceOrdered(
      "icetank::broad_phase::bounds", n, Bounds2{},
      [=](Index b, Index e) {
        Bounds2 r;
        for (Index i = b; i < e; ++i) {
          if (is_big(i)) continue;
          const double cx = 0.5 * (lo(i, 0) + hi(i, 0)), cy = 0.5 * (lo(i, 1) + hi(i, 1));
          r.min_x = std::min(r.min_x, cx);
          r.min_y = std::min(r.min_y, cy);
          r.max_x = std::max(r.max_x, cx);
          r.max_y = std::max(r.max_y, cy);
        }
        return r;
      },
      [](const Bounds2& a, const Bounds2& b) {
        return Bounds2{std::min(a.min_x, b.min_x), std::min(a.min_y, b.min_y), std::max(a.max_x, b.max_x),
                       std::max(a.max_y, b.max_y)};
      });
  const std::int64_t n_small = n - static_cast<std::int64_t>(big_.size());
  if (n_small == 0) {
    grid_.origin_x = grid_.origin_y = 0;
    grid_.nx = grid_.ny = 1;
  } else {
    grid_.origin_x = bounds.min_x;
    grid_.origin_y = bounds.min_y;
    grid_.nx = static_cast<std::int64_t>(std::floor((bounds.max_x - grid_.origin_x) / grid_.cell_m)) + 1;
    grid_.ny = static_cast<std::int64_t>(std::floor((bounds.max_y - grid_.origin_y) / grid_.cell_m)) + 1;
  }
  // A dense table costs O(cells) (4 B each); use it only when the grid is compact relative to the floe count.
  const double n_cells = static_cast<double>(grid_.nx) * static_cast<double>(grid_.ny);
  grid_.dense = !options_.force_sorted_cells && n_cells <= 8.0 * static_cast<double>(n_small) + 4096.0;
}

void BroadPhase::buildCells(const World& world) {
  const Index n = world.floes.size();
  const auto lo = box_lo_;
  const auto hi = box_hi_;
  growView(floe_cell_, n, "icetank::broad_phase::floe_cell");
  const auto cell_of = floe_cell_;
  const auto is_big = is_big_;
  const double ox = grid_.origin_x, oy = grid_.origin_y, inv_h = 1.0 / grid_.cell_m;
  const std::int64_t nx = grid_.nx;
  parallelFor("icetank::broad_phase::cell_keys", n, [=](Index i) {
    const double cx = 0.5 * (lo(i, 0) + hi(i, 0)), cy = 0.5 * (lo(i, 1) + hi(i, 1));
    const auto ix = static_cast<std::int64_t>(std::floor((cx - ox) * inv_h));
    const auto iy = static_cast<std::int64_t>(std::floor((cy - oy) * inv_h));
    cell_of(i) = static_cast<std::uint64_t>(iy * nx + ix);
  });
  const std::int64_t n_small = n - static_cast<std::int64_t>(big_.size());
  growView(grid_.entries, n_small, "icetank::broad_phase::entries");
  grid_.n_entries = n_small;
  grid_.n_keys = 0;
  grid_.drift_m = 0;
  growView(entry_of_, n, "icetank::broad_phase::entry_of");
  std::uint32_t* const entry_of = entry_of_.data();
  CellEntry* const entries = grid_.entries.data();
  if (grid_.dense) {
    // Counting sort by cell: O(N + cells), and floes stay in index order inside a cell.
    const auto n_cells = static_cast<std::int64_t>(grid_.nx * grid_.ny);
    growView(grid_.cell_begin, n_cells + 1, "icetank::broad_phase::cell_begin");
    std::uint32_t* const begin = grid_.cell_begin.data();
    std::fill(begin, begin + n_cells + 1, 0u);
    for (Index i = 0; i < n; ++i)
      if (!is_big(i)) ++begin[cell_of(i) + 1];
    for (std::int64_t c = 0; c < n_cells; ++c) begin[c + 1] += begin[c];
    // Fill with the starts as cursors (each ends at the next cell's start), then shift them back.
    for (Index i = 0; i < n; ++i) {
      if (is_big(i)) continue;
      const std::uint64_t c = cell_of(i);
      entry_of[i] = begin[c];
      entries[begin[c]++] = makeEntry(c, i, lo, hi);
    }
    for (std::int64_t c = n_cells; c > 0; --c) begin[c] = begin[c - 1];
    begin[0] = 0;
    return;
  }
  // Sparse grid: sort (cell, floe) keys in parallel; keys are unique, so the order is deterministic.
  std::int64_t w = 0;
  for (Index i = 0; i < n; ++i)
    if (!is_big(i)) entries[w++] = makeEntry(cell_of(i), i, lo, hi);
  parallelSort("icetank::broad_phase::sort_cells", entries, entries + n_small,
               [](const CellEntry& x, const CellEntry& y) { return x.cell != y.cell ? x.cell < y.cell : x.floe < y.floe; });
  // At most one key per entry, plus the sentinel.
  growView(grid_.cell_keys, n_small, "icetank::broad_phase::cell_keys");
  growView(grid_.cell_key_begin, n_small + 1, "icetank::broad_phase::cell_key_begin");
  for (std::int64_t k = 0; k < n_small; ++k) {
    if (k == 0 || entries[k].cell != entries[k - 1].cell) {
      grid_.cell_keys(grid_.n_keys) = entries[k].cell;
      grid_.cell_key_begin(grid_.n_keys) = k;
      ++grid_.n_keys;
    }
  }
  grid_.cell_key_begin(grid_.n_keys) = n_small;
  parallelFor("icetank::broad_phase::entry_of", n_small,
              [=](Index k) { entry_of[entries[k].floe] = static_cast<std::uint32_t>(k); });
}

BroadPhase::Grid BroadPhase::grid() const {
  Grid g = grid_;   // Views by value: the same allocations, no copy of their contents
  g.lo = box_lo_;
  g.hi = box_hi_;
  return g;
}

template <class BoxView>
BroadPhase::CellEntry BroadPhase::makeEntry(std::uint64_t cell, std::int64_t i, const BoxView& lo, const BoxView& hi) {
  CellEntry e;
  e.cell = cell;
  e.floe = static_cast<std::uint32_t>(i);
  e.min_x = floatBelow(lo(i, 0));
  e.min_y = floatBelow(lo(i, 1));
  e.max_x = floatAbove(hi(i, 0));
  e.max_y = floatAbove(hi(i, 1));
  return e;
}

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

std::int64_t BroadPhase::floeFloePairs(const World& world) {
  const Index n = world.floes.size();
  const Index n_chunks = (n + kFloesPerChunk - 1) / kFloesPerChunk;
  // Count -> scan -> fill in one pass of grid queries: every chunk writes its pairs into its own fixed-size
  // slot (a row of chunk_slots_), counts on past the slot's end without writing, and a chunk that overflowed
  // is re-run after the slots grow (between launches, never inside a body). Then an exclusive scan of the
  // counts places the chunks and a parallel copy compacts them. Running every query twice (count, then fill)
  // was measured at +63 % instructions for this stage (docs/architecture.md, "Kernels and a device backend").
  // The slots are sized from the previous call's largest chunk, so a settled field neither overflows nor
  // reallocates; the first call guesses kFirstPairsPerFloe pairs per floe.
  const auto have_chunks = static_cast<Index>(chunk_slots_.extent(0));
  const auto have_slot = static_cast<std::int64_t>(chunk_slots_.extent(1));
  const std::int64_t first_guess = options_.first_slot_pairs >= 0 ? options_.first_slot_pairs
                                                                  : kFirstPairsPerFloe * std::min<Index>(n, kFloesPerChunk);
  const std::int64_t slot_pairs = nextSlotCapacity(have_slot, max_chunk_pairs_, first_guess, kPairSlotSlack);
  if (have_chunks < n_chunks || slot_pairs != have_slot) {
    chunk_slots_ = PairSlots();   // free first: the old and the new slots need not be held at once
    chunk_slots_ = PairSlots(Kokkos::view_alloc("icetank::broad_phase::chunk_slots", Kokkos::WithoutInitializing),
                             static_cast<std::size_t>(std::max(n_chunks, have_chunks)),
                             static_cast<std::size_t>(slot_pairs));
  }
  if (static_cast<Index>(chunk_counts_.extent(0)) < n_chunks + 1)
    chunk_counts_ = Buffer<std::int64_t>(
        Kokkos::view_alloc("icetank::broad_phase::chunk_counts", Kokkos::WithoutInitializing),
        static_cast<std::size_t>(n_chunks + 1));

  // One chunk of floes [c * kFloesPerChunk, ...): each floe owns the pairs with higher-index partners and
  // writes them, sorted by b, after the chunk's earlier pairs. Floes ascend within a chunk and chunks are
  // placed in order, so the result is sorted by (a, b) whatever the chunking or the thread count.
  // The body holds Views and numbers by value (the grid, the AABBs, the big-floe flags, the slots, the counts).
  const Grid g = grid();
  const auto is_big = is_big_;
  const auto counts = chunk_counts_;
  const auto runChunk = [g, is_big, counts, n](const PairSlots& slots, Index c) {
    const Index begin = c * kFloesPerChunk;
    const Index end = begin + kFloesPerChunk < n ? begin + kFloesPerChunk : n;
    const auto capacity = static_cast<std::int64_t>(slots.extent(1));
    BodyPair* const slot = &slots(c, 0);
    std::int64_t count = 0;
    for (Index i = begin; i < end; ++i) {
      if (is_big(i)) continue;
      const std::int64_t first = count;
      queryGrid(g, load3(g.lo, i), load3(g.hi, i), [&](std::uint32_t j) {
        if (j <= i) return;
        if (count < capacity) slot[count] = BodyPair{floeHandle(i), floeHandle(j)};
        ++count;
      });
      if (count <= capacity) sortSegment(slot + first, count - first);   // else the chunk runs again
    }
    counts(c) = count;
  };
  {
    const PairSlots slots = chunk_slots_;
    parallelForBlocks("icetank::broad_phase::pairs", n, kFloesPerChunk,
                      [runChunk, slots](Index begin, Index) { runChunk(slots, begin / kFloesPerChunk); });
  }

  // Overflow (rare: the field got denser than the margin): grow the slots, keeping the chunks that fitted
  // (Kokkos::resize copies the common extents), and re-run only the chunks that did not.
  std::int64_t max_count = 0;
  overflowed_.clear();
  for (Index c = 0; c < n_chunks; ++c) {
    max_count = std::max(max_count, counts(c));
    if (counts(c) > static_cast<std::int64_t>(chunk_slots_.extent(1))) overflowed_.push_back(c);
  }
  max_chunk_pairs_ = max_count;
  if (!overflowed_.empty()) {
    ++overflow_reruns_;
    Kokkos::resize(chunk_slots_, chunk_slots_.extent(0), static_cast<std::size_t>(grownSlotCapacity(max_count, kPairSlotSlack)));
    const PairSlots slots = chunk_slots_;
    const Index* const rerun = overflowed_.data();
    parallelForCoarse("icetank::broad_phase::pairs_rerun", static_cast<Index>(overflowed_.size()),
                      [runChunk, slots, rerun](Index k) { runChunk(slots, rerun[k]); });
  }

  const std::int64_t total = exclusiveScanInPlace(counts.data(), n_chunks);
  growPairs(main_, total, "icetank::broad_phase::pairs");
  const Buffer<BodyPair> dst = main_;
  const PairSlots slots = chunk_slots_;
  parallelFor("icetank::broad_phase::gather", n_chunks, [=](Index c) {
    const std::int64_t offset = counts(c), count = counts(c + 1) - offset;
    for (std::int64_t k = 0; k < count; ++k) dst(offset + k) = slots(c, k);
  });
  return total;
}

void BroadPhase::largeBodyPairs(const World& world) {
  // Serial on the host: few big floes and rigid pieces (the rigid bodies are host structs); each queries the
  // grid with the same kernel function as the chunks.
  extra_.clear();
  const Grid g = grid();
  const auto lo = box_lo_;
  const auto hi = box_hi_;
  // Big floes: against the grid and against each other (few of them: brute force).
  for (std::size_t a = 0; a < big_.size(); ++a) {
    const std::uint32_t i = big_[a];
    const Eigen::Vector3d ilo = load3(lo, i), ihi = load3(hi, i);
    queryGrid(g, ilo, ihi, [&](std::uint32_t j) {
      extra_.push_back(i < j ? BodyPair{floeHandle(i), floeHandle(j)} : BodyPair{floeHandle(j), floeHandle(i)});
    });
    for (std::size_t b = a + 1; b < big_.size(); ++b)
      if (overlaps(ilo, ihi, load3(lo, big_[b]), load3(hi, big_[b])))
        extra_.push_back({floeHandle(i), floeHandle(big_[b])});
  }
  // Rigid bodies: every collision piece queries the grid and the big floes.
  const std::size_t n_bodies = world.bodies.size();
  for (std::size_t r = 0; r < n_bodies; ++r) {
    const BodyHandle rh = rigidHandle(r);
    const std::size_t n_pieces = rigidPieceCount(world, r);
    for (std::size_t k = 0; k < n_pieces; ++k) {
      const PieceAabb box = rigidPieceAabb(world, r, k);
      queryGrid(g, box.min_m, box.max_m, [&](std::uint32_t j) { extra_.push_back({floeHandle(j), rh}); });
      for (std::uint32_t i : big_)
        if (overlaps(box.min_m, box.max_m, load3(lo, i), load3(hi, i))) extra_.push_back({floeHandle(i), rh});
    }
  }
  // Rigid-rigid: only where the solver can use the contact, i.e. a dynamic body is involved, or the
  // vessel meets the level ice (its crushing drives the sheet's fracture, Sec. 5.5.4).
  for (std::size_t r = 0; r < n_bodies; ++r) {
    for (std::size_t s = r + 1; s < n_bodies; ++s) {
      const RigidBody& A = world.bodies[r];
      const RigidBody& B = world.bodies[s];
      const bool vessel_level = (A.role == BodyRole::Vessel && B.role == BodyRole::LevelIce) ||
                                (A.role == BodyRole::LevelIce && B.role == BodyRole::Vessel);
      if (!(A.isDynamic() || B.isDynamic() || vessel_level)) continue;
      const std::size_t na = rigidPieceCount(world, r), nb = rigidPieceCount(world, s);
      bool hit = false;
      for (std::size_t p = 0; p < na && !hit; ++p) {
        const PieceAabb pa = rigidPieceAabb(world, r, p);
        for (std::size_t q = 0; q < nb && !hit; ++q) {
          const PieceAabb pb = rigidPieceAabb(world, s, q);
          const Eigen::Vector3d lo_a = pa.min_m.array() - kBoxReach_m, hi_a = pa.max_m.array() + kBoxReach_m;
          hit = overlaps(lo_a, hi_a, pb.min_m, pb.max_m);
        }
      }
      if (hit) extra_.push_back({rigidHandle(r), rigidHandle(s)});
    }
  }
  std::sort(extra_.begin(), extra_.end());
  extra_.erase(std::unique(extra_.begin(), extra_.end()), extra_.end());
}

PairView BroadPhase::findPairs(const World& world) {
  // Boxes and pairs of the last call are reusable only for the same floe set (header comment).
  const Index n = world.floes.size();
  const bool same_floes = have_boxes_ && n == n_floes_ && world.floes.layoutStamp() == layout_stamp_;
  n_floes_ = n;
  layout_stamp_ = world.floes.layoutStamp();
  have_boxes_ = true;
  if (same_floes) {
    n_refreshed_ = refreshBoxes(world, false);
  } else {
    // A new floe set: every floe's box without a margin, the margin from their mean extent, then every box
    // grown by it.
    margin_m_ = 0;
    n_refreshed_ = refreshBoxes(world, true);
    margin_m_ = options_.margin_per_extent * meanBoxExtent_m(n);
    if (margin_m_ > 0) {
      const auto lo = box_lo_, hi = box_hi_;
      const double m = margin_m_;
      parallelFor("icetank::broad_phase::grow_boxes", n, [=](Index i) {
        for (int c = 0; c < 3; ++c) {
          lo(i, c) -= m;
          hi(i, c) += m;
        }
      });
    }
  }
  // Past a quarter of the floes, querying them all is cheaper than keeping and merging.
  rebuilt_all_ = !same_floes || 4 * n_refreshed_ > n || !updateCellsInPlace();
  if (rebuilt_all_) {
    ++full_rebuilds_;
    chooseGrid(world);
    buildCells(world);
    n_main_ = floeFloePairs(world);
  } else if (n_refreshed_in_grid_ > 0) {
    // Pairs of floes that were in the grid change (floes that left it this call lose theirs).
    n_main_ = updateFloeFloePairs();
  }
  largeBodyPairs(world);
  const std::int64_t n_main = n_main_;
  if (extra_.empty()) return PairView(main_.data(), static_cast<std::size_t>(n_main));
  const auto all = [](const BodyPair&) { return true; };
  const auto n_extra = static_cast<std::int64_t>(extra_.size());
  const std::int64_t n_all =
      mergeSortedPairs(main_, n_main, true, all, extra_.data(), n_extra, merged_, kept_counts_, fresh_begin_);
  return PairView(merged_.data(), static_cast<std::size_t>(n_all));
}

void BroadPhase::findPairs(const World& world, std::vector<BodyPair>& pairs) {
  const PairView found = findPairs(world);
  pairs.assign(found.data(), found.data() + found.extent(0));
}

double BroadPhase::bytesPerFloe() const {
  if (n_floes_ == 0) return 0;
  double bytes = static_cast<double>(
      is_big_.extent(0) * sizeof(std::uint8_t) + floe_cell_.extent(0) * sizeof(std::uint64_t) +
      grid_.entries.extent(0) * sizeof(CellEntry) + grid_.cell_begin.extent(0) * sizeof(std::uint32_t) +
      grid_.cell_keys.extent(0) * sizeof(std::uint64_t) + grid_.cell_key_begin.extent(0) * sizeof(std::int64_t) +
      chunk_counts_.extent(0) * sizeof(std::int64_t) +
      chunk_slots_.extent(0) * chunk_slots_.extent(1) * sizeof(BodyPair) +
      (main_.extent(0) + merged_.extent(0) + extra_.capacity()) * sizeof(BodyPair) +
      (box_lo_.extent(0) + box_hi_.extent(0) + ref_position_m_.extent(0)) * 3 * sizeof(double) +
      ref_orientation_.extent(0) * 4 * sizeof(double) + refreshed_.extent(0) * sizeof(std::uint8_t) +
      (refreshed_small_.extent(0) + entry_of_.extent(0)) * sizeof(std::uint32_t) +
      (fresh_.extent(0) + main_next_.extent(0)) * sizeof(BodyPair) +
      (fresh_counts_.extent(0) + kept_counts_.extent(0) + fresh_begin_.extent(0)) * sizeof(std::int64_t));
  return bytes / static_cast<double>(n_floes_);
}

}  // namespace icetank
