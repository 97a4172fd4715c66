#pragma once
// Checks of floes that arrive one by one (a floe file) rather than from a generator: the same value rules
// as the scenario's <ice> (floe_rules.hpp), the outline inside the tank, no two floes overlapping, and no
// floe inside the vessel's collision hull at its initial pose. A generator guarantees the geometric rules
// by construction (Metrikin Sec. 4.3.2); a list written by hand does not.
//
// The overlap pass is a uniform grid of bounding boxes (spatial_grid.hpp) plus the exact area of
// intersection of convex pieces, so it costs O(N) for N floes of similar size, not O(N^2) (10^6 floes in a
// few seconds). Touching is allowed (a grid of square floes shares edges); an overlap of more than 1e-9 of
// the smaller piece's area is not.
#include "kernels/types/scenario.hpp"
#include "kernels/world/floes.hpp"
#include "kernels/world/rigid_body.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace icetank::icefield {

// Where the floes came from: the file and, per floe, its 1-based line (for "line 12" in messages).
struct FloeListSource {
  std::string file;
  std::vector<std::uint32_t> line;   // empty: floes are named "floe K" (0-based index)
  std::string element(std::size_t floe) const;
};

// Values, tank containment and mutual overlap. Throws InputError naming the file and line.
void validateListedFloes(const std::vector<FloeSpec>& floes, const FloeListSource& source, const TankSpec& tank,
                         double water_density_kgpm3);

// No floe overlaps the xy footprint of a collision piece of `vessel` (world pose as set up) whose height
// range meets the floe's. Throws InputError naming the floe's line and the vessel's initial position.
void validateFloesClearOfVessel(const std::vector<FloeSpec>& floes, const FloeListSource& source,
                                const RigidBody& vessel);

// Area [m^2] of the intersection of two counter-clockwise convex polygons (Sutherland-Hodgman clipping).
double convexIntersectionArea(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b);

}  // namespace icetank::icefield
