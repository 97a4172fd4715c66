#pragma once
// Benchmark scenes for perf/ and the tests (collision and solver drivers): a dense, non-overlapping field of
// convex polygonal floes at equilibrium inside tank walls, and a box vessel pushing into it. Deliberately
// simple and fast to build for 10^6 floes; the ice-field generators of scenarios/icefield are the real thing.
#include "kernels/world/world.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace icetank {

// Convex floes with 5-10 vertices on a jittered tensor grid whose column widths and row heights are uniform
// in [floe_min_m, floe_max_m]; each is a chamfered grid cell shrunk to the requested area concentration
// (concentrations above ~0.8 are capped by a 2 % gap). No two floes overlap. Centre height
// h (0.5 - rho_i/rho_w), the equilibrium of a free-floating prism. Deterministic in `seed` (CounterRng,
// stream IceField).
std::vector<FloeSpec> makeBenchmarkFloes(std::int64_t n_floes, double concentration, double floe_min_m,
                                         double floe_max_m, double thickness_m, std::uint64_t seed);
// Floes [first, first + count) of the same field (the same specs as the whole call gives for them).
std::vector<FloeSpec> makeBenchmarkFloes(std::int64_t n_floes, double concentration, double floe_min_m,
                                         double floe_max_m, double thickness_m, std::uint64_t seed,
                                         std::int64_t first, std::int64_t count);

// World with the floes of makeBenchmarkFloes, default environment and four static tank walls around them
// (a berth of kVesselBerth_m on the -x side for the vessel of addBoxVessel).
World makeBenchmarkField(std::int64_t n_floes, double concentration, double floe_min_m, double floe_max_m,
                         double thickness_m, std::uint64_t seed);

inline constexpr double kVesselBerth_m = 130.0;   // free water between the west wall and the field

// The same world around any floes (for example a field read from a floe file, perf/scaling/scene_step_bench
// --floe-file): the floes as given, default environment, the four walls of addFieldWalls.
World makeBenchmarkWorld(const std::vector<FloeSpec>& floes);

// Four static tank walls around the world's floes, with the vessel berth of kVesselBerth_m on the -x side.
void addFieldWalls(World& world);

// Adds four static box walls (role Wall) enclosing [min, max] in xy, from z = -depth_m to +2 m [m].
void addTankWalls(World& world, const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m, double depth_m);

// Adds a kinematic box vessel (length x beam x height, centre at the water plane) moving along +x at
// speed_mps, centred on the field in y with its bow bow_overlap_m into the field's west edge. Sets
// World::vessel and returns the body index.
std::size_t addBoxVessel(World& world, double speed_mps = 1.0, double bow_overlap_m = 1.0,
                         const Eigen::Vector3d& size_m = Eigen::Vector3d(100, 20, 10));

// Waterplane area of the floes over the area of their bounding rectangle (the field's concentration).
double floeConcentration(const World& world);

}  // namespace icetank
