#include "collision/broad_phase.hpp"

#include "kernels/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace icetank {

namespace {

// Floes per chunk of the pair search: each chunk collects its pairs in its own buffer (one pass, no count
// pass), and the buffers are concatenated in chunk order.
constexpr Index kFloesPerChunk = 1024;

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
void sortSegment(BodyPair* p, std::int64_t n) {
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
  return o;
}

void BroadPhase::chooseGrid(const World& world) {
  const FloeBuffers& f = world.floes;
  const Index n = f.size();
  const auto lo = f.aabb_min_m;
  const auto hi = f.aabb_max_m;
  // Mean xy extent (ordered reduction: the same sum at any thread count), then the big-floe threshold.
  const double sum_extent = parallelReduceOrdered(
      "icetank::broad_phase::mean_extent", n, 0.0,
      [&](Index b, Index e) {
        double s = 0;
        for (Index i = b; i < e; ++i) s += std::max(hi(i, 0) - lo(i, 0), hi(i, 1) - lo(i, 1));
        return s;
      },
      [](double a, double b) { return a + b; });
  const double mean_extent = n > 0 ? sum_extent / static_cast<double>(n) : 1.0;
  const double big_extent = options_.big_floe_factor * mean_extent;
  is_big_.resize(static_cast<std::size_t>(n));
  const auto is_big = is_big_.data();
  parallelFor("icetank::broad_phase::classify", n, [&](Index i) {
    const double ext = std::max(hi(i, 0) - lo(i, 0), hi(i, 1) - lo(i, 1));
    is_big[i] = ext > big_extent ? 1 : 0;
  });
  big_.clear();
  for (Index i = 0; i < n; ++i)
    if (is_big_[static_cast<std::size_t>(i)]) big_.push_back(static_cast<std::uint32_t>(i));

  // Centres of all small floes overlapping a box lie within half the largest small extent of it. Cells are a
  // fraction of that extent, so a query's cell range hugs that reach (coarse cells would scan far more
  // floes than can overlap); a query scans each row of its range as one contiguous run of entries.
  const double max_small = parallelReduceOrdered(
      "icetank::broad_phase::max_extent", n, 0.0,
      [&](Index b, Index e) {
        double m = 0;
        for (Index i = b; i < e; ++i)
          if (!is_big[i]) m = std::max(m, std::max(hi(i, 0) - lo(i, 0), hi(i, 1) - lo(i, 1)));
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
  max_small_m_ = max_small > 0 ? max_small : 1.0;
  cell_m_ = max_small_m_ / static_cast<double>(std::max(1, options_.cells_per_extent));

  const Bounds2 bounds = parallelReduceOrdered(
      "icetank::broad_phase::bounds", n, Bounds2{},
      [&](Index b, Index e) {
        Bounds2 r;
        for (Index i = b; i < e; ++i) {
          if (is_big[i]) continue;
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
    origin_x_ = origin_y_ = 0;
    nx_ = ny_ = 1;
  } else {
    origin_x_ = bounds.min_x;
    origin_y_ = bounds.min_y;
    nx_ = static_cast<std::int64_t>(std::floor((bounds.max_x - origin_x_) / cell_m_)) + 1;
    ny_ = static_cast<std::int64_t>(std::floor((bounds.max_y - origin_y_) / cell_m_)) + 1;
  }
  // A dense table costs O(cells) (4 B each); use it only when the grid is compact relative to the floe count.
  const double n_cells = static_cast<double>(nx_) * static_cast<double>(ny_);
  dense_ = !options_.force_sorted_cells && n_cells <= 8.0 * static_cast<double>(n_small) + 4096.0;
}

void BroadPhase::buildCells(const World& world) {
  const FloeBuffers& f = world.floes;
  const Index n = f.size();
  const auto lo = f.aabb_min_m;
  const auto hi = f.aabb_max_m;
  floe_cell_.resize(static_cast<std::size_t>(n));
  const auto cell_of = floe_cell_.data();
  const double ox = origin_x_, oy = origin_y_, inv_h = 1.0 / cell_m_;
  const std::int64_t nx = nx_;
  parallelFor("icetank::broad_phase::cell_keys", n, [&](Index i) {
    const double cx = 0.5 * (lo(i, 0) + hi(i, 0)), cy = 0.5 * (lo(i, 1) + hi(i, 1));
    const auto ix = static_cast<std::int64_t>(std::floor((cx - ox) * inv_h));
    const auto iy = static_cast<std::int64_t>(std::floor((cy - oy) * inv_h));
    cell_of[i] = static_cast<std::uint64_t>(iy * nx + ix);
  });
  const std::int64_t n_small = n - static_cast<std::int64_t>(big_.size());
  entries_.resize(static_cast<std::size_t>(n_small));
  if (dense_) {
    // Counting sort by cell: O(N + cells), and floes stay in index order inside a cell.
    const auto n_cells = static_cast<std::size_t>(nx_ * ny_);
    cell_begin_.assign(n_cells + 1, 0);
    for (Index i = 0; i < n; ++i)
      if (!is_big_[static_cast<std::size_t>(i)]) ++cell_begin_[cell_of[i] + 1];
    for (std::size_t c = 0; c < n_cells; ++c) cell_begin_[c + 1] += cell_begin_[c];
    // Fill with the starts as cursors (each ends at the next cell's start), then shift them back.
    for (Index i = 0; i < n; ++i) {
      if (is_big_[static_cast<std::size_t>(i)]) continue;
      const std::uint64_t c = cell_of[i];
      entries_[cell_begin_[c]++] = makeEntry(c, i, lo, hi);
    }
    for (std::size_t c = n_cells; c > 0; --c) cell_begin_[c] = cell_begin_[c - 1];
    cell_begin_[0] = 0;
    return;
  }
  // Sparse grid: sort (cell, floe) keys in parallel; keys are unique, so the order is deterministic.
  std::size_t w = 0;
  for (Index i = 0; i < n; ++i)
    if (!is_big_[static_cast<std::size_t>(i)]) entries_[w++] = makeEntry(cell_of[i], i, lo, hi);
  parallelSort("icetank::broad_phase::sort_cells", entries_.begin(), entries_.end(),
               [](const CellEntry& x, const CellEntry& y) { return x.cell != y.cell ? x.cell < y.cell : x.floe < y.floe; });
  cell_keys_.clear();
  cell_key_begin_.clear();
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    if (k == 0 || entries_[k].cell != entries_[k - 1].cell) {
      cell_keys_.push_back(entries_[k].cell);
      cell_key_begin_.push_back(static_cast<std::int64_t>(k));
    }
  }
  cell_key_begin_.push_back(static_cast<std::int64_t>(entries_.size()));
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

void BroadPhase::rowRange(std::int64_t iy, std::int64_t x0, std::int64_t x1, std::int64_t& begin,
                          std::int64_t& end) const {
  // Cells of one row are consecutive keys, and entries are sorted by key: the run is one contiguous range.
  const auto first = static_cast<std::uint64_t>(iy * nx_ + x0), last = static_cast<std::uint64_t>(iy * nx_ + x1);
  if (dense_) {
    begin = cell_begin_[first];
    end = cell_begin_[last + 1];
    return;
  }
  const auto b = std::lower_bound(cell_keys_.begin(), cell_keys_.end(), first);
  const auto e = std::upper_bound(b, cell_keys_.end(), last);
  begin = cell_key_begin_[static_cast<std::size_t>(b - cell_keys_.begin())];
  end = cell_key_begin_[static_cast<std::size_t>(e - cell_keys_.begin())];
}

template <class Emit>
void BroadPhase::queryGrid(const World& world, const Eigen::Vector3d& qlo, const Eigen::Vector3d& qhi,
                           const Emit& emit) const {
  if (entries_.empty()) return;
  // References, not View copies: a copy per query would touch the Views' reference counts per floe.
  const auto& lo = world.floes.aabb_min_m;
  const auto& hi = world.floes.aabb_max_m;
  // Centres of small floes that can overlap the query box lie within half the largest extent of it.
  const double reach = 0.5 * max_small_m_, inv_h = 1.0 / cell_m_;
  const auto clampX = [&](double x) {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((x - origin_x_) * inv_h)), 0, nx_ - 1);
  };
  const auto clampY = [&](double y) {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((y - origin_y_) * inv_h)), 0, ny_ - 1);
  };
  if (qhi.x() + reach < origin_x_ || qhi.y() + reach < origin_y_) return;
  if (qlo.x() - reach > origin_x_ + static_cast<double>(nx_) * cell_m_ ||
      qlo.y() - reach > origin_y_ + static_cast<double>(ny_) * cell_m_)
    return;
  const std::int64_t x0 = clampX(qlo.x() - reach), x1 = clampX(qhi.x() + reach);
  const std::int64_t y0 = clampY(qlo.y() - reach), y1 = clampY(qhi.y() + reach);
  for (std::int64_t iy = y0; iy <= y1; ++iy) {
    std::int64_t b, e;
    rowRange(iy, x0, x1, b, e);
    for (std::int64_t k = b; k < e; ++k) {
      // The entry's own float box first (contiguous, in cell order); the exact test only for survivors.
      const CellEntry& c = entries_[static_cast<std::size_t>(k)];
      if (c.min_x > qhi.x() || qlo.x() > c.max_x || c.min_y > qhi.y() || qlo.y() > c.max_y) continue;
      if (overlaps(qlo, qhi, load3(lo, c.floe), load3(hi, c.floe))) emit(c.floe);
    }
  }
}

void BroadPhase::floeFloePairs(const World& world, std::vector<BodyPair>& out) {
  const Index n = world.floes.size();
  const auto lo = world.floes.aabb_min_m;
  const auto hi = world.floes.aabb_max_m;
  const Index n_chunks = (n + kFloesPerChunk - 1) / kFloesPerChunk;
  if (static_cast<Index>(chunk_pairs_.size()) < n_chunks) chunk_pairs_.resize(static_cast<std::size_t>(n_chunks));
  std::vector<BodyPair>* const chunks = chunk_pairs_.data();
  const auto is_big = is_big_.data();
  // One pass: each floe owns the pairs with higher-index partners and appends them, sorted by b, to its
  // chunk's buffer. Floes ascend within a chunk and chunks are concatenated in order, so the result is
  // sorted by (a, b) whatever the chunking or the thread count. The buffers keep their capacity.
  // Not count -> scan -> fill: a count pass repeats every grid query, and measured +63 % instructions for
  // this stage and +10 % for the whole step in the perf gate (docs/architecture.md, "Kernels and a device
  // backend"); a device build would pay that, the host build does not.
  parallelForBlocks("icetank::broad_phase::pairs", n, kFloesPerChunk, [&](Index begin, Index end) {
    // Work on a local vector (its storage swapped in and out): the chunks' vector headers sit next to each
    // other, and appending through them from two threads would share their cache lines.
    std::vector<BodyPair> buf;
    buf.swap(chunks[begin / kFloesPerChunk]);
    buf.clear();
    for (Index i = begin; i < end; ++i) {
      if (is_big[i]) continue;
      const std::size_t first = buf.size();
      queryGrid(world, load3(lo, i), load3(hi, i), [&](std::uint32_t j) {
        if (j > i) buf.push_back({floeHandle(i), floeHandle(j)});
      });
      sortSegment(buf.data() + first, static_cast<std::int64_t>(buf.size() - first));
    }
    buf.swap(chunks[begin / kFloesPerChunk]);
  });
  chunk_offsets_.resize(static_cast<std::size_t>(n_chunks) + 1);
  for (Index c = 0; c < n_chunks; ++c)
    chunk_offsets_[static_cast<std::size_t>(c)] = static_cast<std::int64_t>(chunks[c].size());
  const std::int64_t total = exclusiveScanInPlace(chunk_offsets_.data(), n_chunks);
  out.resize(static_cast<std::size_t>(total));
  const std::int64_t* const offsets = chunk_offsets_.data();
  BodyPair* const dst = out.data();
  parallelFor("icetank::broad_phase::gather", n_chunks,
              [&](Index c) { std::copy(chunks[c].begin(), chunks[c].end(), dst + offsets[c]); });
}

void BroadPhase::largeBodyPairs(const World& world) {
  extra_.clear();
  const auto lo = world.floes.aabb_min_m;
  const auto hi = world.floes.aabb_max_m;
  // Big floes: against the grid and against each other (few of them: brute force).
  for (std::size_t a = 0; a < big_.size(); ++a) {
    const std::uint32_t i = big_[a];
    const Eigen::Vector3d ilo = load3(lo, i), ihi = load3(hi, i);
    queryGrid(world, ilo, ihi, [&](std::uint32_t j) {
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
      queryGrid(world, box.min_m, box.max_m, [&](std::uint32_t j) { extra_.push_back({floeHandle(j), rh}); });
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
          hit = overlaps(pa.min_m, pa.max_m, pb.min_m, pb.max_m);
        }
      }
      if (hit) extra_.push_back({rigidHandle(r), rigidHandle(s)});
    }
  }
  std::sort(extra_.begin(), extra_.end());
  extra_.erase(std::unique(extra_.begin(), extra_.end()), extra_.end());
}

void BroadPhase::findPairs(const World& world, std::vector<BodyPair>& pairs) {
  n_floes_ = world.floes.size();
  chooseGrid(world);
  buildCells(world);
  largeBodyPairs(world);
  if (extra_.empty()) {
    floeFloePairs(world, pairs);
    return;
  }
  floeFloePairs(world, main_);
  pairs.resize(main_.size() + extra_.size());
  std::merge(main_.begin(), main_.end(), extra_.begin(), extra_.end(), pairs.begin());
}

double BroadPhase::bytesPerFloe() const {
  if (n_floes_ == 0) return 0;
  double bytes =
      static_cast<double>(is_big_.capacity() * sizeof(std::uint8_t) + floe_cell_.capacity() * sizeof(std::uint64_t) +
                          entries_.capacity() * sizeof(CellEntry) + cell_begin_.capacity() * sizeof(std::uint32_t) +
                          cell_keys_.capacity() * sizeof(std::uint64_t) +
                          cell_key_begin_.capacity() * sizeof(std::int64_t) +
                          chunk_offsets_.capacity() * sizeof(std::int64_t) +
                          (main_.capacity() + extra_.capacity()) * sizeof(BodyPair));
  for (const std::vector<BodyPair>& c : chunk_pairs_) bytes += static_cast<double>(c.capacity() * sizeof(BodyPair));
  return bytes / static_cast<double>(n_floes_);
}

}  // namespace icetank
