// Dense ice field in one pass (docs/icefield.md, "Dense field"): Metrikin's packing (Sec. 4.3.2) cannot get
// above ~80 % (his Sec. 7); a tessellation can, because it covers the rectangle completely and each cell is
// then shrunk to the target. Steps:
//  1. target sizes d_i from the size law, sum d_i^2 = c A, largest first (size_distribution.hpp);
//  2. seeds: discs of radius r_i = d_i sqrt(kSeedCoverage / (pi c)) dropped at random, without overlap, into
//     the rectangle (grid-accelerated; a disc that finds no room shrinks). The discs cover ~kSeedCoverage of
//     the rectangle, far below the jamming limit, so this is quick;
//  3. the power diagram of the seeds weighted by r_i^2 (CGAL's regular triangulation; a seed's cell grows with
//     its weight, so cell areas follow d_i^2 / c). Disjoint discs are never hidden: each centre lies in its
//     own cell. Eight far dummy seeds bound the diagram; cells are clipped to the rectangle. Cells are convex
//     by construction and together tile the rectangle;
//  4. size bounds and narrowness: cells whose equivalent side ratio exceeds d_lim or whose final size exceeds
//     d_max are split across their long axis through the centroid; cells below d_min are dropped;
//  5. every cell is shrunk about its centroid by s = sqrt(c A / sum of kept cell areas), so the ice area is
//     exactly c A (s <= 1: a shrunk convex cell stays inside its own cell, so floes never overlap).
// Steps 3-5 run per cell in parallel; CGAL's insertion is serial (fine: < 3 s for 10^6 seeds).
#include "scenarios/icefield/generators.hpp"

#include "kernels/parallel.hpp"
#include "kernels/random.hpp"
#include "scenarios/icefield/size_distribution.hpp"
#include "scenarios/icefield/spatial_grid.hpp"
#include "kernels/math/constants.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace icetank::icefield {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K, CGAL::Regular_triangulation_vertex_base_2<K>>;
using Fb = CGAL::Regular_triangulation_face_base_2<K>;
using Rt = CGAL::Regular_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb, Fb>>;
using WeightedPoint = K::Weighted_point_2;

constexpr double kSeedCoverage = 0.4;           // area fraction of the seed discs (RSA jams near 0.55)
constexpr int kSeedAttempts = 32;               // per radius level
constexpr double kSeedShrink = 0.8;             // radius factor after a level fails
constexpr std::uint32_t kDummy = std::numeric_limits<std::uint32_t>::max();
constexpr double kMaxLinearScale = 1.0 - 1e-6;  // keeps a gap between neighbours (touching counts as overlap)
constexpr int kMaxRounds = 8;          // split/drop rounds (each halves the cells it splits)

struct Seeds {
  std::vector<Eigen::Vector2d> centre_m;
  std::vector<double> radius_m;
};

// Step 2: random sequential adsorption of the seed discs, largest first.
Seeds placeSeeds(const IceFieldSpec& spec, const std::vector<double>& sizes, std::int64_t& unplaced) {
  const Aabb2 region = fieldRegion(spec);
  const double radius_factor = std::sqrt(kSeedCoverage / (kPi * spec.concentration));
  Seeds seeds;
  seeds.centre_m.reserve(sizes.size());
  seeds.radius_m.reserve(sizes.size());
  const double largest_m = sizes.empty() ? 1.0 : 2.0 * radius_factor * sizes.front();
  UniformBoxGrid grid(region, largest_m);
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    CounterRng rng(spec.seed, RandomStream::IceField, 5, i);
    bool placed = false;
    for (double r = radius_factor * sizes[i]; !placed && r > 1e-3 * radius_factor * sizes[i]; r *= kSeedShrink) {
      for (int attempt = 0; attempt < kSeedAttempts && !placed; ++attempt) {
        const Eigen::Vector2d p(rng.uniform(region.x_min, region.x_max), rng.uniform(region.y_min, region.y_max));
        const Aabb2 box{p.x() - r, p.y() - r, p.x() + r, p.y() + r};
        const bool hit = grid.anyOverlap(box, [&](std::uint32_t id) {
          const double reach = r + seeds.radius_m[id];
          return (seeds.centre_m[id] - p).squaredNorm() < reach * reach;
        });
        if (hit) continue;
        grid.insert(static_cast<std::uint32_t>(seeds.centre_m.size()), box);
        seeds.centre_m.push_back(p);
        seeds.radius_m.push_back(r);
        placed = true;
      }
    }
    if (!placed) ++unplaced;
  }
  return seeds;
}

// Step 3: the power cells of the seeds, clipped to the rectangle, in seed order (count, scan, fill).
FlatPolygons powerCells(const Seeds& seeds, const Aabb2& region) {
  const Index n = static_cast<Index>(seeds.centre_m.size());
  std::vector<std::pair<WeightedPoint, std::uint32_t>> points;
  points.reserve(static_cast<std::size_t>(n) + 8);
  for (Index i = 0; i < n; ++i) {
    const Eigen::Vector2d& c = seeds.centre_m[i];
    points.emplace_back(WeightedPoint(K::Point_2(c.x(), c.y()), seeds.radius_m[i] * seeds.radius_m[i]),
                        static_cast<std::uint32_t>(i));
  }
  const double reach = 3.0 * std::max(region.width(), region.height());
  const double cx = 0.5 * (region.x_min + region.x_max), cy = 0.5 * (region.y_min + region.y_max);
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4;
    points.emplace_back(WeightedPoint(K::Point_2(cx + reach * std::cos(a), cy + reach * std::sin(a)), 0.0), kDummy);
  }
  Rt rt;
  rt.insert(points.begin(), points.end());

  std::vector<Rt::Vertex_handle> vertex(static_cast<std::size_t>(n));
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v)
    if (v->info() != kDummy) vertex[v->info()] = v;

  // Capacity of each cell: its degree plus the four corners clipping may add.
  std::vector<std::uint32_t> capacity(static_cast<std::size_t>(n)), start(static_cast<std::size_t>(n) + 1);
  parallelFor("icetank::icefield::power_degree", n, [&](Index i) {
    std::uint32_t deg = 0;
    if (vertex[i] != Rt::Vertex_handle()) {
      auto f = rt.incident_faces(vertex[i]), end = f;
      do ++deg; while (++f != end);
    }
    capacity[i] = deg + 4;
  });
  exclusiveScan(capacity.data(), n, start.data());
  std::vector<Eigen::Vector2d> slots(start[n]);
  std::vector<std::uint32_t> count(static_cast<std::size_t>(n), 0);
  parallelFor("icetank::icefield::power_cells", n, [&](Index i) {
    if (vertex[i] == Rt::Vertex_handle()) return;   // hidden (cannot happen for disjoint discs)
    // Dual vertices and clipping scratch on the stack; a cell of more than 60 neighbours (never seen in
    // practice) falls back to the heap.
    constexpr int kStack = 64;
    Eigen::Vector2d raw_stack[kStack], clip_stack[kStack];
    std::vector<Eigen::Vector2d> heap;
    Eigen::Vector2d* raw = raw_stack;
    Eigen::Vector2d* clip = clip_stack;
    const int cap = static_cast<int>(capacity[i]);
    if (cap > kStack) {
      heap.resize(2 * static_cast<std::size_t>(cap));
      raw = heap.data();
      clip = heap.data() + cap;
    }
    int m = 0;
    auto f = rt.incident_faces(vertex[i]), end = f;   // counter-clockwise: the dual vertices go CCW too
    do {
      const K::Point_2 c = rt.weighted_circumcenter(f);
      const Eigen::Vector2d p(c.x(), c.y());
      if (m == 0 || (p - raw[m - 1]).squaredNorm() > 1e-24) raw[m++] = p;   // co-circular: one vertex
    } while (++f != end);
    if (m > 1 && (raw[0] - raw[m - 1]).squaredNorm() <= 1e-24) --m;
    const int k = m >= 3 ? clipToBox(raw, m, region, slots.data() + start[i], clip) : 0;
    count[i] = static_cast<std::uint32_t>(k >= 3 ? k : 0);
  });

  FlatPolygons cells;
  cells.offset.resize(static_cast<std::size_t>(n) + 1);
  exclusiveScan(count.data(), n, cells.offset.data());
  cells.vertices_m.resize(cells.offset[n]);
  parallelFor("icetank::icefield::power_compact", n, [&](Index i) {
    std::copy_n(slots.data() + start[i], count[i], cells.vertices_m.data() + cells.offset[i]);
  });
  return cells;
}

// Splits a convex polygon across its principal long axis through the centroid.
void splitInHalves(const Eigen::Vector2d* v, int n, FlatPolygons& out) {
  const Eigen::Vector2d axis = principalLongAxis(v, n);
  const double offset = axis.dot(centroidOf(v, n));
  std::vector<Eigen::Vector2d> half(static_cast<std::size_t>(n) + 1);
  int m = clipToHalfPlane(v, n, axis, offset, half.data());
  if (m >= 3) out.add(half.data(), m);
  m = clipToHalfPlane(v, n, -axis, -offset, half.data());
  if (m >= 3) out.add(half.data(), m);
}

}  // namespace

GeneratedField generateDenseField(const IceFieldSpec& spec) {
  GeneratedField out;
  const Aabb2 region = fieldRegion(spec);
  const double target_m2 = spec.concentration * region.area();
  const std::vector<double> sizes = drawFloeSizes(spec, target_m2, 4);
  std::int64_t unplaced = 0;
  const Seeds seeds = placeSeeds(spec, sizes, unplaced);
  FlatPolygons cells = powerCells(seeds, region);

  // Steps 4-5: split too-narrow and too-large cells, drop too-small ones, rescale; repeat until stable
  // (dropping raises the scale a little, which may push a cell over d_max).
  std::int64_t split = 0, dropped = 0;
  double scale2 = spec.concentration;   // area factor: the cells tile the rectangle
  for (int round = 0; round < kMaxRounds; ++round) {
    const Index n = cells.size();
    std::vector<std::int8_t> action(static_cast<std::size_t>(n));   // 0 keep, 1 split, -1 drop
    parallelFor("icetank::icefield::dense_classify", n, [&](Index i) {
      const double area = signedAreaOf(cells.data(i), cells.count(i));
      const double size = std::sqrt(scale2 * area);
      if (size < spec.d_min_m)
        action[i] = -1;
      else if (size > spec.d_max_m || equivalentAspectRatio(cells.data(i), cells.count(i)) > spec.d_lim)
        action[i] = 1;
      else
        action[i] = 0;
    });
    const bool changed = std::any_of(action.begin(), action.end(), [](std::int8_t a) { return a != 0; });
    if (changed) {
      FlatPolygons next;
      next.vertices_m.reserve(cells.vertices_m.size() + 64);
      next.offset.reserve(cells.offset.size() + 16);
      for (Index i = 0; i < n; ++i) {
        if (action[i] == 0) next.add(cells.data(i), cells.count(i));
        else if (action[i] == 1) splitInHalves(cells.data(i), cells.count(i), next), ++split;
        else ++dropped;
      }
      cells = std::move(next);
    }
    const double kept_m2 = parallelReduceOrdered(
        "icetank::icefield::dense_area", cells.size(), 0.0,
        [&](Index b, Index e) {
          double s = 0;
          for (Index i = b; i < e; ++i) s += signedAreaOf(cells.data(i), cells.count(i));
          return s;
        },
        [](double a, double b) { return a + b; });
    scale2 = kept_m2 > 0 ? target_m2 / kept_m2 : 1.0;
    if (!changed) break;
  }
  const double scale = std::min(std::sqrt(scale2), kMaxLinearScale);
  out.target_reached = scale * scale >= scale2 * (1 - 2e-6);

  const Index n = cells.size();
  out.nominal_size_m.resize(static_cast<std::size_t>(n));
  parallelFor("icetank::icefield::dense_shrink", n, [&](Index i) {
    Eigen::Vector2d* v = cells.vertices_m.data() + cells.offset[i];
    const int m = cells.count(i);
    scaleAbout(v, m, centroidOf(v, m), scale);
    const double size = std::sqrt(signedAreaOf(v, m));
    out.nominal_size_m[i] = Eigen::Vector2d(size, size);
  });
  out.polygons = std::move(cells);
  const std::int64_t violations = parallelReduceOrdered(
      "icetank::icefield::dense_check", n, std::int64_t(0),
      [&](Index b, Index e) {
        std::int64_t bad = 0;
        for (Index i = b; i < e; ++i) {
          const double size = out.nominal_size_m[i].x();
          bad += size < spec.d_min_m * (1 - 1e-9) || size > spec.d_max_m * (1 + 1e-9) ||
                 equivalentAspectRatio(out.polygons.data(i), out.polygons.count(i)) > spec.d_lim * (1 + 1e-9);
        }
        return bad;
      },
      [](std::int64_t a, std::int64_t b) { return a + b; });

  std::ostringstream msg;
  msg << "dense field: " << seeds.centre_m.size() << " seeds (" << unplaced << " found no room), " << split
      << " cells split (size > d_max or side ratio > d_lim), " << dropped << " dropped (size < d_min)";
  if (violations > 0) msg << "; " << violations << " floes still outside [d_min, d_max] or above d_lim";
  if (!out.target_reached) msg << "; the kept cells cannot reach the target: achieved " << scale * scale / scale2 * spec.concentration;
  out.notes.push_back(msg.str());
  return out;
}

}  // namespace icetank::icefield
