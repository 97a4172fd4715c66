#pragma once
// The broken-ice generators behind generateIceField (ice_field.hpp), one file each. They produce bare
// outlines (world xy, counter-clockwise, convex) inside the field rectangle; ice_field.cpp turns them into
// FloeSpecs with per-floe properties and computes the statistics.
#include "kernels/types/scenario.hpp"
#include "kernels/world/rigid_body.hpp"
#include "scenarios/icefield/convex_polygon.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace icetank::icefield {

// What a generator returns.
struct GeneratedField {
  FlatPolygons polygons;                       // the floes, in placement order
  std::vector<Eigen::Vector2d> nominal_size_m; // per floe: its size (length, width in its own frame) [m]
  bool target_reached = false;                 // the generator reached the target concentration
  std::vector<std::string> notes;              // warnings and corrections, for the console and the report
};

// The field rectangle of a spec [m].
inline Aabb2 fieldRegion(const IceFieldSpec& spec) { return {spec.x_min_m, spec.y_min_m, spec.x_max_m, spec.y_max_m}; }

// Level ice over the field rectangle, Sec. 4.3.1; strips when the thickness varies along x (level_ice.cpp).
std::vector<LevelIce> generateLevelIce(const IceFieldSpec& spec, const IceProperties& ice,
                                       const FluidProperties& fluid);

// Metrikin 2014, Sec. 4.3.2, Fig. 14 with Algorithms 2 and 3 (random_field.cpp). Serial, as the paper's.
GeneratedField generateRandomField(const IceFieldSpec& spec);

// Regular floes on a grid with jitter (grid_field.cpp; the paper names it but does not describe it).
GeneratedField generateGridField(const IceFieldSpec& spec);

// Sizes from a power law or a lognormal, placed largest first (size_distributed_field.cpp).
GeneratedField generateSizeDistributedField(const IceFieldSpec& spec);

// Power diagram of disc-packed weighted seeds, cells shrunk to the target concentration (dense_field.cpp).
GeneratedField generateDenseField(const IceFieldSpec& spec);

}  // namespace icetank::icefield
