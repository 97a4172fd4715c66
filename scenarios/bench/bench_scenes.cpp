#include "scenarios/bench/bench_scenes.hpp"

#include "kernels/geometry/polygon.hpp"
#include "kernels/geometry/triangle_mesh.hpp"
#include "kernels/random.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace icetank {

namespace {

constexpr double kIceDensity_kgpm3 = 900.0;
constexpr double kWaterDensity_kgpm3 = 1025.0;

// A convex polygon with 5-10 vertices inside the convex quadrilateral q (CCW): c of its corners (1..4) are
// chamfered, r of the chamfers (0..2) are rounded by a middle point pushed towards the corner. A point in
// the triangle of a chord and its corner keeps the outline convex.
// Vertex count of a chamfered quad: the first draw of its generator (so it can be known without building it).
int chamferedVertexCount(CounterRng& rng) { return rng.integer(5, 10); }

// Vertex count of floe k of makeBenchmarkFloes (the first draw of its CounterRng, see below).
std::int64_t benchmarkFloeVertexCount(std::uint64_t seed, std::int64_t k) {
  CounterRng rng(seed, RandomStream::IceField, 3, static_cast<std::uint64_t>(k));
  return chamferedVertexCount(rng);
}

Polygon2 chamferedQuad(const Eigen::Vector2d q[4], CounterRng& rng) {
  const int m = chamferedVertexCount(rng);
  const int c = std::min(4, m - 4), r = m - 4 - c;
  const int first = rng.integer(0, 3);
  Polygon2 p;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d& v = q[k];
    const int slot = (k - first + 4) % 4;   // which corners get chamfers, from a random first one
    if (slot >= c) {
      p.push_back(v);
      continue;
    }
    const double t = rng.uniform(0.15, 0.35);
    const Eigen::Vector2d a = v + t * (q[(k + 3) % 4] - v), b = v + t * (q[(k + 1) % 4] - v);
    p.push_back(a);
    if (slot < r) p.push_back(0.5 * (a + b) + 0.4 * (v - 0.5 * (a + b)));
    p.push_back(b);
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
  return makeBenchmarkFloes(n_floes, concentration, floe_min_m, floe_max_m, thickness_m, seed, 0, n_floes);
}

std::vector<FloeSpec> makeBenchmarkFloes(std::int64_t n_floes, double concentration, double floe_min_m,
                                         double floe_max_m, double thickness_m, std::uint64_t seed,
                                         std::int64_t first, std::int64_t count) {
  if (n_floes < 0 || !(concentration > 0 && concentration <= 1) || !(floe_min_m > 0) ||
      !(floe_max_m >= floe_min_m) || !(thickness_m > 0))
    throw std::invalid_argument("makeBenchmarkFloes: need n >= 0, 0 < concentration <= 1, 0 < d_min <= d_max, h > 0");
  if (first < 0 || count < 0 || first + count > n_floes)
    throw std::invalid_argument("makeBenchmarkFloes: the range [first, first + count) must lie in [0, n)");
  // A tensor grid with column widths and row heights uniform in [d_min, d_max]; its nodes are jittered by up
  // to 0.2 d_min (cells stay convex), each cell holds one chamfered quadrilateral shrunk about its centroid
  // until floe area / cell area is the concentration. Shrunk cells stay inside their own cells: no overlaps.
  const auto cols = static_cast<std::int64_t>(std::ceil(std::sqrt(static_cast<double>(std::max<std::int64_t>(n_floes, 1)))));
  const std::int64_t rows = (n_floes + cols - 1) / cols;
  std::vector<double> xs(static_cast<std::size_t>(cols) + 1, 0.0), ys(static_cast<std::size_t>(rows) + 1, 0.0);
  for (std::int64_t i = 0; i < cols; ++i) {
    CounterRng rng(seed, RandomStream::IceField, 0, static_cast<std::uint64_t>(i));
    xs[static_cast<std::size_t>(i) + 1] = xs[static_cast<std::size_t>(i)] + rng.uniform(floe_min_m, floe_max_m);
  }
  for (std::int64_t j = 0; j < rows; ++j) {
    CounterRng rng(seed, RandomStream::IceField, 1, static_cast<std::uint64_t>(j));
    ys[static_cast<std::size_t>(j) + 1] = ys[static_cast<std::size_t>(j)] + rng.uniform(floe_min_m, floe_max_m);
  }
  const double jitter = 0.2 * floe_min_m;
  const auto node = [&](std::int64_t i, std::int64_t j) {
    CounterRng rng(seed, RandomStream::IceField, 2, static_cast<std::uint64_t>(j * (cols + 1) + i));
    return Eigen::Vector2d(xs[static_cast<std::size_t>(i)] + rng.uniform(-jitter, jitter),
                           ys[static_cast<std::size_t>(j)] + rng.uniform(-jitter, jitter));
  };
  std::vector<FloeSpec> specs(static_cast<std::size_t>(count));
  for (std::int64_t k = first; k < first + count; ++k) {
    const std::int64_t i = k % cols, j = k / cols;
    const Eigen::Vector2d quad[4] = {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)};
    CounterRng rng(seed, RandomStream::IceField, 3, static_cast<std::uint64_t>(k));
    Polygon2 poly = chamferedQuad(quad, rng);
    const double cell_area = signedArea(Polygon2(quad, quad + 4));
    const double f = std::min(0.98, std::sqrt(concentration * cell_area / signedArea(poly)));
    const Eigen::Vector2d c = centroid(poly);
    FloeSpec& s = specs[static_cast<std::size_t>(k - first)];
    s.outline_world_m.reserve(poly.size());
    for (const auto& v : poly) s.outline_world_m.push_back(c + f * (v - c));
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
  // In slices, into buffers reserved once: the specs (one heap outline each) never exist for the whole field
  // at once, so set-up does not raise the peak memory above the simulation's own (10^6 floes).
  constexpr std::int64_t kSlice = 1 << 16;
  std::int64_t n_vertices = 0;
  for (std::int64_t k = 0; k < n_floes; ++k) n_vertices += benchmarkFloeVertexCount(seed, k);
  world.floes.reserve(n_floes, n_vertices);
  for (std::int64_t first = 0; first < n_floes; first += kSlice) {
    const std::int64_t count = std::min(kSlice, n_floes - first);
    world.floes.append(makeBenchmarkFloes(n_floes, concentration, floe_min_m, floe_max_m, thickness_m, seed,
                                          first, count));
  }
  addFieldWalls(world);
  return world;
}

World makeBenchmarkWorld(const std::vector<FloeSpec>& floes) {
  World world;
  world.floes.append(floes);
  addFieldWalls(world);
  return world;
}

void addFieldWalls(World& world) {
  Eigen::Vector2d lo(0, 0), hi(1, 1);
  if (world.floes.size() > 0) {
    lo = floeMin(world);
    hi = floeMax(world);
  }
  addTankWalls(world, lo - Eigen::Vector2d(kVesselBerth_m, 5.0), hi + Eigen::Vector2d(5.0, 5.0), 10.0);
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
