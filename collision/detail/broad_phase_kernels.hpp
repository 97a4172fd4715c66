#pragma once
// The broad phase's kernel helpers (collision/broad_phase.cpp: the grid and the full rebuild;
// collision/broad_phase_boxes.cpp: the enlarged boxes and the kept pairs): the grid query, the float boxes
// of the cell entries, the pair buffers and the parallel merge of sorted pair lists. Internal to collision/.
#include "collision/broad_phase.hpp"
#include "collision/detail/sat.hpp"
#include "kernels/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace icetank {
namespace broad_phase_detail {

// Every box reaches this far beyond the AABB on top of the margin (rigid pieces' boxes too): twice the narrow phase's contact-breaking
// distance (Metrikin Sec. 5.1: pieces less than kContactBreaking_m apart are in contact), so that every pair
// the narrow phase can make a contact of is passed on, with room for the rounding of the box corners. Without
// it, a pair whose AABBs are 0 < gap <= 1e-10 m apart (a piece just broken off level ice, at its crack) was
// dropped here while the narrow phase would have kept it.
inline constexpr double kBoxReach_m = 2.0 * collision_detail::kContactBreaking_m;

// Floes per chunk of the pair search: each chunk writes its pairs into its own slot (one pass of queries,
// no count pass), and the slots are compacted in chunk order.
inline constexpr Index kFloesPerChunk = 1024;
// Slot size (nextSlotCapacity, kernels/buffer.hpp): the previous call's largest chunk count * 1.25 plus
// kPairSlotSlack pairs; the first call guesses kFirstPairsPerFloe per floe (a packed field has about 3: six
// neighbours, half of them with a higher index).
inline constexpr std::int64_t kPairSlotSlack = 64;
inline constexpr std::int64_t kFirstPairsPerFloe = 4;

// Grows a pair View on the host between launches to at least n (geometric: a settled field does not
// reallocate); contents are not kept (each call rewrites them).
inline void growPairs(Buffer<BodyPair>& v, std::int64_t n, const char* label) {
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
ICETANK_KERNEL inline void sortSegment(BodyPair* p, std::int64_t n) {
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

}  // namespace broad_phase_detail

template <class BoxView>
BroadPhase::CellEntry BroadPhase::makeEntry(std::uint64_t cell, std::int64_t i, const BoxView& lo, const BoxView& hi) {
  CellEntry e;
  e.cell = cell;
  e.floe = static_cast<std::uint32_t>(i);
  e.min_x = broad_phase_detail::floatBelow(lo(i, 0));
  e.min_y = broad_phase_detail::floatBelow(lo(i, 1));
  e.max_x = broad_phase_detail::floatAbove(hi(i, 0));
  e.max_y = broad_phase_detail::floatAbove(hi(i, 1));
  return e;
}

}  // namespace icetank
