// Grid-distributed ice field (named but not described in Metrikin 2014, Sec. 4.3; definition in
// docs/icefield.md, "Grid field"):
//  - the field rectangle is cut into nx x ny cells, nx = max(1, round(L / d_max)), pitch p = L / nx (same
//    along y), so the pitch is within a factor 2/3 .. 2 of d_max and the cells tile the rectangle exactly;
//  - each cell holds one floe: a rectangle sqrt(c) p_x x sqrt(c) p_y, or a Fig. 13 polygon scaled to the
//    cell's box and then uniformly to the area c p_x p_y (capped so that it stays inside the cell);
//  - the floe is shifted by a uniform jitter of up to grid_jitter * p per axis, limited to the free room of
//    its cell, so floes never touch and the concentration is exactly c for rectangles.
// Cells are independent, so the floes are made in parallel, each from its own counter-based stream.
#include "scenarios/icefield/generators.hpp"

#include "kernels/parallel.hpp"
#include "kernels/random.hpp"
#include "scenarios/icefield/candidate_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace icetank::icefield {

namespace {
// Largest linear fill of a cell: keeps a gap of a millionth of the pitch between neighbours, since a zero
// gap counts as an overlap (convex_polygon.hpp).
constexpr double kMaxLinearFill = 1.0 - 1e-6;
constexpr int kPolygonRedraws = 16;   // polygonal floes: draws of the Fig. 13 shape per cell at most
}  // namespace

GeneratedField generateGridField(const IceFieldSpec& spec) {
  GeneratedField out;
  const Aabb2 region = fieldRegion(spec);
  const int nx = std::max(1, static_cast<int>(std::lround(region.width() / spec.d_max_m)));
  const int ny = std::max(1, static_cast<int>(std::lround(region.height() / spec.d_max_m)));
  const double px = region.width() / nx, py = region.height() / ny;
  const bool rect = spec.shape == IceFieldSpec::Shape::Rectangular;
  const int per_floe = rect ? 4 : spec.n_ver;
  const Index cells = static_cast<Index>(nx) * ny;

  out.polygons.vertices_m.resize(static_cast<std::size_t>(cells * per_floe));
  out.polygons.offset.resize(static_cast<std::size_t>(cells + 1));
  out.nominal_size_m.resize(static_cast<std::size_t>(cells));
  for (Index c = 0; c <= cells; ++c) out.polygons.offset[c] = static_cast<std::uint32_t>(c * per_floe);

  Eigen::Vector2d* vertices = out.polygons.vertices_m.data();
  Eigen::Vector2d* nominal = out.nominal_size_m.data();
  const double concentration = spec.concentration, jitter = spec.grid_jitter, t = spec.t_m;
  const int n_ver = spec.n_ver;
  const std::uint64_t seed = spec.seed;
  parallelFor("icetank::icefield::grid_cells", cells, [=](Index c) {
    CounterRng rng(seed, RandomStream::IceField, 1, static_cast<std::uint64_t>(c));
    Eigen::Vector2d* v = vertices + c * per_floe;
    const int i = static_cast<int>(c % nx), j = static_cast<int>(c / nx);
    const Eigen::Vector2d centre(region.x_min + (i + 0.5) * px, region.y_min + (j + 0.5) * py);
    double fill = 0;   // linear size of the floe's box relative to the cell
    if (rect) {
      fill = std::min(std::sqrt(concentration), kMaxLinearFill);
      makeCandidatePolygon(IceFieldSpec::Shape::Rectangular, 4, t, Eigen::Vector2d(fill * px, fill * py), rng, v);
    } else {
      // A Fig. 13 polygon may fill too little of its box for the target: redraw it (same stream) a few
      // times before settling for the largest that fits.
      Eigen::Vector2d local[kMaxCandidateVertices];   // the Fig. 13 start needs 4 slots even for a triangle
      double area_fraction = 0;
      for (int attempt = 0; attempt < kPolygonRedraws && area_fraction < concentration; ++attempt) {
        randomConvexPolygonInUnitSquare(n_ver, t, rng, local);
        // Box of the Fig. 13 polygon -> the cell, centred; then scale to the target area if it fits.
        const Aabb2 box = boundsOf(local, n_ver);
        for (int k = 0; k < n_ver; ++k)
          v[k] = Eigen::Vector2d(((local[k].x() - box.x_min) / box.width() - 0.5) * px,
                                 ((local[k].y() - box.y_min) / box.height() - 0.5) * py);
        area_fraction = signedAreaOf(v, n_ver) / (px * py);
      }
      fill = std::min(std::sqrt(concentration / area_fraction), kMaxLinearFill);
      for (int k = 0; k < n_ver; ++k) v[k] *= fill;
    }
    // Jitter within the free room of the cell (never across into a neighbour's).
    const double room_x = 0.5 * (1.0 - fill) * px, room_y = 0.5 * (1.0 - fill) * py;
    const double jx = std::min(jitter * px, room_x), jy = std::min(jitter * py, room_y);
    const Eigen::Vector2d shift = centre + Eigen::Vector2d(rng.uniform(-jx, jx), rng.uniform(-jy, jy));
    for (int k = 0; k < per_floe; ++k) v[k] += shift;
    nominal[c] = Eigen::Vector2d(fill * px, fill * py);
  });

  const double area_m2 = parallelReduceOrdered(
      "icetank::icefield::grid_area", cells, 0.0,
      [&](Index b, Index e) {
        double s = 0;
        for (Index c = b; c < e; ++c) s += signedAreaOf(out.polygons.data(c), per_floe);
        return s;
      },
      [](double a, double b) { return a + b; });
  const double achieved = area_m2 / region.area();
  out.target_reached = achieved >= concentration - 1e-3;
  if (!out.target_reached) {
    std::ostringstream msg;
    msg << "grid field: polygonal floes cannot reach concentration " << concentration
        << " inside their cells (a Fig. 13 polygon fills only part of its box); achieved " << achieved
        << "; use rectangles or the dense generator";
    out.notes.push_back(msg.str());
  }
  return out;
}

}  // namespace icetank::icefield
