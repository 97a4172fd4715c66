#include "collision/broad_phase.hpp"

#include "collision/detail/broad_phase_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace icetank {

using namespace broad_phase_detail;

namespace {
// A rigid piece's box as the broad phase tests it: its AABB reaching kBoxReach_m further, as every floe's
// box does (broad_phase_kernels.hpp).
PieceAabb reachingPieceBox(const World& world, std::size_t body, std::size_t k) {
  PieceAabb box = rigidPieceAabb(world, body, k);
  box.min_m.array() -= kBoxReach_m;
  box.max_m.array() += kBoxReach_m;
  return box;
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
  const double mean_extent = n > 0 ? meanBoxExtent_m(n) : 1.0;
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
      const PieceAabb box = reachingPieceBox(world, r, k);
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
        const PieceAabb pa = reachingPieceBox(world, r, p);
        for (std::size_t q = 0; q < nb && !hit; ++q) {
          const PieceAabb pb = reachingPieceBox(world, s, q);
          hit = overlaps(pa.min_m, pa.max_m, pb.min_m, pb.max_m);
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
