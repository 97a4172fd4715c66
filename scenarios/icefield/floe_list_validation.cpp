// Checks of listed floes (scenarios/icefield/floe_list_validation.hpp).
#include "scenarios/icefield/floe_list_validation.hpp"

#include "kernels/types/input_error.hpp"
#include "scenarios/icefield/convex_polygon.hpp"
#include "scenarios/icefield/floe_rules.hpp"
#include "scenarios/icefield/spatial_grid.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace icetank::icefield {

namespace {

constexpr double kOverlapAreaTolerance = 1e-9;   // of the smaller piece: clipping noise of touching floes

// The convex pieces of a floe (the outline itself when it is convex).
const std::vector<std::vector<Eigen::Vector2d>>& piecesOf(const FloeSpec& f,
                                                          std::vector<std::vector<Eigen::Vector2d>>& scratch) {
  if (!f.convex_pieces_world_m.empty()) return f.convex_pieces_world_m;
  scratch.assign(1, f.outline_world_m);
  return scratch;
}

Aabb2 boxOf(const std::vector<Eigen::Vector2d>& p) { return boundsOf(p.data(), static_cast<int>(p.size())); }

double absArea(const std::vector<Eigen::Vector2d>& p) {
  return std::abs(signedAreaOf(p.data(), static_cast<int>(p.size())));
}

// Largest relative overlap of two sets of convex pieces: intersection area over the smaller piece's area.
double overlapArea(const std::vector<std::vector<Eigen::Vector2d>>& a,
                   const std::vector<std::vector<Eigen::Vector2d>>& b, bool& overlapping) {
  double total = 0;
  overlapping = false;
  for (const auto& pa : a)
    for (const auto& pb : b) {
      if (!boxesOverlap(boxOf(pa), boxOf(pb))) continue;
      const double area = convexIntersectionArea(pa, pb);
      total += area;
      if (area > kOverlapAreaTolerance * std::min(absArea(pa), absArea(pb))) overlapping = true;
    }
  return total;
}

void checkValues(const FloeSpec& f, const FloeListSource& src, std::size_t k, const TankSpec& tank,
                 double water_density_kgpm3) {
  const std::pair<const char*, std::string> rules[] = {
      {"density_kgpm3", iceDensityProblem(f.density_kgpm3, water_density_kgpm3)},
      {"thickness_m", thicknessProblem(f.thickness_m, tank)},
      {"sigma_f_Pa", strengthProblem(f.sigma_f_Pa)},
      {"sigma_c_Pa", strengthProblem(f.sigma_c_Pa)},
      {"center_z_m", centerHeightProblem(f.center_z_m, tank)}};
  for (const auto& [name, problem] : rules)
    if (!problem.empty()) throw InputError(src.file, src.element(k), std::string(name) + ": " + problem);
  for (const auto& v : f.outline_world_m)
    if (!(v.x() >= 0 && v.x() <= tank.length_m && std::abs(v.y()) <= 0.5 * tank.width_m))
      throw InputError(src.file, src.element(k),
                       "the outline vertex (" + messageNumber(v.x()) + ", " + messageNumber(v.y()) +
                           ") m is outside the tank; expected every vertex inside [0, " + messageNumber(tank.length_m) +
                           "] x [" + messageNumber(-0.5 * tank.width_m) + ", " + messageNumber(0.5 * tank.width_m) +
                           "] m (/scenario/scene/tank)");
}

}  // namespace

std::string FloeListSource::element(std::size_t floe) const {
  return floe < line.size() ? "line " + std::to_string(line[floe]) : "floe " + std::to_string(floe);
}

double convexIntersectionArea(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  // Clip a by the inner half-plane of each edge of b; buffers grow by at most one vertex per clip.
  std::vector<Eigen::Vector2d> cur = a, next(a.size() + b.size() + 1);
  for (std::size_t e = 0; e < b.size() && !cur.empty(); ++e) {
    const Eigen::Vector2d& p = b[e];
    const Eigen::Vector2d& q = b[(e + 1) % b.size()];
    const Eigen::Vector2d normal(q.y() - p.y(), p.x() - q.x());   // outward for a counter-clockwise b
    next.resize(cur.size() + 1);
    const int n = clipToHalfPlane(cur.data(), static_cast<int>(cur.size()), normal, normal.dot(p), next.data());
    next.resize(static_cast<std::size_t>(n));
    std::swap(cur, next);
  }
  return cur.size() < 3 ? 0.0 : std::abs(signedAreaOf(cur.data(), static_cast<int>(cur.size())));
}

void validateListedFloes(const std::vector<FloeSpec>& floes, const FloeListSource& src, const TankSpec& tank,
                         double water_density_kgpm3) {
  if (floes.empty()) return;
  double size_sum_m = 0;
  std::vector<Aabb2> boxes(floes.size());
  for (std::size_t k = 0; k < floes.size(); ++k) {
    checkValues(floes[k], src, k, tank, water_density_kgpm3);
    boxes[k] = boxOf(floes[k].outline_world_m);
    size_sum_m += std::max(boxes[k].width(), boxes[k].height());
  }
  // Cells of about the mean floe size: a query then meets O(1) neighbours. At most ~4 cells per floe, so that
  // a few tiny floes in a big tank do not allocate a huge grid.
  const Aabb2 tank_box{0, -0.5 * tank.width_m, tank.length_m, 0.5 * tank.width_m};
  const auto max_cells = std::max<std::int64_t>(1024, 4 * static_cast<std::int64_t>(floes.size()));
  UniformBoxGrid grid(tank_box, std::max(size_sum_m / static_cast<double>(floes.size()), 1e-9 * tank.length_m),
                      max_cells);
  std::vector<std::vector<Eigen::Vector2d>> scratch_a, scratch_b;
  for (std::size_t k = 0; k < floes.size(); ++k) {
    const auto& pa = piecesOf(floes[k], scratch_a);
    std::size_t other = 0;
    double area = 0;
    const bool hit = grid.anyOverlap(boxes[k], [&](std::uint32_t j) {
      bool overlapping = false;
      area = overlapArea(pa, piecesOf(floes[j], scratch_b), overlapping);
      other = j;
      return overlapping;
    });
    if (hit)
      throw InputError(src.file, src.element(k),
                       "the floe overlaps the floe of " + src.element(other) + " (by " + messageNumber(area) +
                           " m^2); expected floes that do not overlap (touching is allowed)");
    grid.insert(static_cast<std::uint32_t>(k), boxes[k]);
  }
}

void validateFloesClearOfVessel(const std::vector<FloeSpec>& floes, const FloeListSource& src,
                                const RigidBody& vessel) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  struct Footprint {
    std::vector<Eigen::Vector2d> polygon;   // CCW convex hull of the piece's vertices in xy
    Aabb2 box;
    double z_min_m, z_max_m;
  };
  std::vector<Footprint> footprints;
  for (const ConvexPolyhedron& piece : vessel.collision_pieces) {
    std::vector<K::Point_2> pts, hull;
    Footprint fp{{}, {}, 1e300, -1e300};
    for (const auto& v : piece.vertices_m) {
      const Eigen::Vector3d w = vessel.position_m + vessel.orientation * v;
      pts.emplace_back(w.x(), w.y());
      fp.z_min_m = std::min(fp.z_min_m, w.z());
      fp.z_max_m = std::max(fp.z_max_m, w.z());
    }
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));   // counter-clockwise
    if (hull.size() < 3) continue;
    for (const auto& p : hull) fp.polygon.emplace_back(p.x(), p.y());
    fp.box = boxOf(fp.polygon);
    footprints.push_back(std::move(fp));
  }
  std::vector<std::vector<Eigen::Vector2d>> scratch;
  for (std::size_t k = 0; k < floes.size(); ++k) {
    const FloeSpec& f = floes[k];
    const Aabb2 box = boxOf(f.outline_world_m);
    for (const Footprint& fp : footprints) {
      if (f.center_z_m + 0.5 * f.thickness_m < fp.z_min_m || f.center_z_m - 0.5 * f.thickness_m > fp.z_max_m) continue;
      if (!boxesOverlap(box, fp.box)) continue;
      bool overlapping = false;
      const double area = overlapArea(piecesOf(f, scratch), {fp.polygon}, overlapping);
      if (overlapping)
        throw InputError(src.file, src.element(k),
                         "the floe overlaps the vessel's collision hull (by " + messageNumber(area) +
                             " m^2 in plan view) at its initial position (/scenario/scene/vessel/initial_position_m); "
                             "expected floes clear of the hull: move the floe or the vessel");
    }
  }
}

}  // namespace icetank::icefield
