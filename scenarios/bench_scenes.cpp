#include "scenarios/bench_scenes.hpp"

#include "kernels/geometry/polygon.hpp"
#include "kernels/geometry/triangle_mesh.hpp"
#include "kernels/random.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace icetank {

namespace {

constexpr double kIceDensity_kgpm3 = 900.0;
constexpr double kWaterDensity_kgpm3 = 1025.0;

// A convex polygon with k vertices on the boundary of the square of side s centred at the origin, at
// jittered angles: points of a convex curve taken in angular order are in convex position.
Polygon2 squarePolygon(double s, CounterRng& rng) {
  const int k = rng.integer(5, 10);
  const double phase = rng.uniform(0.0, 2.0 * M_PI);
  Polygon2 p;
  p.reserve(static_cast<std::size_t>(k));
  for (int j = 0; j < k; ++j) {
    const double t = phase + 2.0 * M_PI * (j + 0.5 + 0.6 * (rng.uniform() - 0.5)) / k;
    const double c = std::cos(t), sn = std::sin(t);
    const double r = 0.5 * s / std::max(std::abs(c), std::abs(sn));
    p.emplace_back(r * c, r * sn);
  }
  return p;
}

Eigen::Vector2d floeMin(const World& w) {
  Eigen::Vector2d m(1e300, 1e300);
  for (std::int64_t i = 0; i < w.floes.size(); ++i)
    m = m.cwiseMin(Eigen::Vector2d(w.floes.aabb_min_m(i, 0), w.floes.aabb_min_m(i, 1)));
  return m;
}
Eigen::Vector2d floeMax(const World& w) {
  Eigen::Vector2d m(-1e300, -1e300);
  for (std::int64_t i = 0; i < w.floes.size(); ++i)
    m = m.cwiseMax(Eigen::Vector2d(w.floes.aabb_max_m(i, 0), w.floes.aabb_max_m(i, 1)));
  return m;
}

}  // namespace

std::vector<FloeSpec> makeBenchmarkFloes(std::int64_t n_floes, double concentration, double floe_min_m,
                                         double floe_max_m, double thickness_m, std::uint64_t seed) {
  if (n_floes < 0 || !(concentration > 0 && concentration <= 1) || !(floe_min_m > 0) ||
      !(floe_max_m >= floe_min_m) || !(thickness_m > 0))
    throw std::invalid_argument("makeBenchmarkFloes: need n >= 0, 0 < concentration <= 1, 0 < d_min <= d_max, h > 0");
  const auto n = static_cast<std::size_t>(n_floes);
  std::vector<double> d(n);
  std::vector<Polygon2> shape(n);
  for (std::size_t i = 0; i < n; ++i) {
    CounterRng rng(seed, RandomStream::IceField, 0, i);
    d[i] = rng.uniform(floe_min_m, floe_max_m);
    shape[i] = squarePolygon(d[i], rng);
  }
  // Shelf packing of the boxes, largest first, in rows of width sqrt(total box area).
  const double gap = 0.02 * floe_min_m;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] != d[b] ? d[a] > d[b] : a < b; });
  double box_area = 0, ice_area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    box_area += (d[i] + gap) * (d[i] + gap);
    ice_area += signedArea(shape[i]);
  }
  const double width = std::sqrt(box_area);
  std::vector<Eigen::Vector2d> center(n);
  std::vector<double> slack_y(n);
  double x = 0, y = 0, row_h = 0, used_w = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    const double b = d[i] + gap;
    if (x > 0 && x + b > width) {
      y += row_h;
      x = 0;
      row_h = 0;
    }
    if (x == 0) row_h = b;
    center[i] = {x + 0.5 * b, y + 0.5 * b};
    slack_y[i] = row_h - b;
    x += b;
    used_w = std::max(used_w, x);
  }
  const double height = y + row_h;
  const double packed = n > 0 ? ice_area / (used_w * height) : concentration;
  // Spread the boxes about the origin until the concentration is the requested one, then jitter each floe
  // inside the free space this opens around its box (the jittered grid).
  const double spread = packed > concentration ? std::sqrt(packed / concentration) : 1.0;
  std::vector<FloeSpec> specs(n);
  for (std::size_t i = 0; i < n; ++i) {
    CounterRng rng(seed, RandomStream::IceField, 1, i);
    const double b = d[i] + gap;
    const double free_xy = 0.45 * (spread - 1.0) * b;
    Eigen::Vector2d c = spread * center[i];
    c.x() += rng.uniform(-free_xy, free_xy);
    c.y() += rng.uniform(-free_xy, free_xy + spread * slack_y[i]);
    FloeSpec& s = specs[i];
    s.outline_world_m.reserve(shape[i].size());
    for (const auto& v : shape[i]) s.outline_world_m.push_back(v + c);
    s.thickness_m = thickness_m;
    s.density_kgpm3 = kIceDensity_kgpm3;
    s.center_z_m = thickness_m * (0.5 - kIceDensity_kgpm3 / kWaterDensity_kgpm3);
  }
  return specs;
}

void addTankWalls(World& world, const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, double depth_m) {
  const double t = 2.0, top = 2.0;
  const double zc = 0.5 * (top - depth_m), hz = 0.5 * (top + depth_m);
  const Eigen::Vector2d c = 0.5 * (min_m + max_m), half = 0.5 * (max_m - min_m);
  const Eigen::Vector3d centers[4] = {{min_m.x() - 0.5 * t, c.y(), zc}, {max_m.x() + 0.5 * t, c.y(), zc},
                                      {c.x(), min_m.y() - 0.5 * t, zc}, {c.x(), max_m.y() + 0.5 * t, zc}};
  const Eigen::Vector3d halves[4] = {{0.5 * t, half.y() + t, hz}, {0.5 * t, half.y() + t, hz},
                                     {half.x(), 0.5 * t, hz}, {half.x(), 0.5 * t, hz}};
  const char* names[4] = {"wall_west", "wall_east", "wall_south", "wall_north"};
  for (int k = 0; k < 4; ++k) {
    RigidBody w;
    w.name = names[k];
    w.role = BodyRole::Wall;
    w.motion = MotionType::Static;
    w.position_m = centers[k];
    w.collision_pieces.push_back(makeBox(Eigen::Vector3d::Zero(), halves[k], names[k]));
    w.setMass(0, Eigen::Vector3d::Zero());
    w.updateAabb();
    world.bodies.push_back(std::move(w));
  }
}

World makeBenchmarkField(std::int64_t n_floes, double concentration, double floe_min_m, double floe_max_m,
                         double thickness_m, std::uint64_t seed) {
  World world;
  world.floes.append(makeBenchmarkFloes(n_floes, concentration, floe_min_m, floe_max_m, thickness_m, seed));
  Eigen::Vector2d lo(0, 0), hi(1, 1);
  if (world.floes.size() > 0) {
    lo = floeMin(world);
    hi = floeMax(world);
  }
  addTankWalls(world, lo - Eigen::Vector2d(kVesselBerth_m, 5.0), hi + Eigen::Vector2d(5.0, 5.0), 10.0);
  return world;
}

std::size_t addBoxVessel(World& world, double speed_mps, double bow_overlap_m, const Eigen::Vector3d& size_m) {
  Eigen::Vector2d lo(0, 0), hi(0, 0);
  if (world.floes.size() > 0) {
    lo = floeMin(world);
    hi = floeMax(world);
  }
  RigidBody v;
  v.name = "box_vessel";
  v.role = BodyRole::Vessel;
  v.motion = MotionType::Kinematic;
  v.position_m = Eigen::Vector3d(lo.x() + bow_overlap_m - 0.5 * size_m.x(), 0.5 * (lo.y() + hi.y()), 0.0);
  v.velocity_mps = Eigen::Vector3d(speed_mps, 0, 0);
  const Eigen::Vector3d half = 0.5 * size_m;
  v.collision_pieces.push_back(makeBox(Eigen::Vector3d::Zero(), half, "hull"));
  v.fluid_mesh = std::make_shared<TriangleMesh>(makeBoxMesh(Eigen::Vector3d::Zero(), half));
  v.fluid_mesh_volume_m3 = size_m.prod();
  const double mass = kWaterDensity_kgpm3 * size_m.x() * size_m.y() * half.z();   // floats at half height
  const Eigen::Vector3d sq = size_m.cwiseProduct(size_m);
  v.setMass(mass, mass / 12.0 * Eigen::Vector3d(sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y()));
  v.updateAabb();
  world.bodies.push_back(std::move(v));
  world.vessel = static_cast<int>(world.bodies.size() - 1);
  return world.bodies.size() - 1;
}

double floeConcentration(const World& world) {
  if (world.floes.size() == 0) return 0;
  double area = 0;
  for (std::int64_t i = 0; i < world.floes.size(); ++i) area += world.floes.area_m2(i);
  const Eigen::Vector2d lo = floeMin(world), hi = floeMax(world);
  return area / ((hi.x() - lo.x()) * (hi.y() - lo.y()));
}

}  // namespace icetank
