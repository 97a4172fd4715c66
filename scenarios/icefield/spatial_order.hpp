#pragma once
// Spatial (Z-order) sorting of a generated ice field.
//
// Why: every stage reads a floe together with its spatial neighbours (broad-phase cells, narrow-phase pairs,
// contact rows). Generators emit floes in whatever order they grow them (the dense field in seed order, i.e.
// scattered over the whole region), so neighbours in space land far apart in the floe buffers and each pair
// costs cache misses. Sorting once, when the scene is built, by the Morton code of the floe's centre puts
// neighbours next to each other in memory; ids are assigned on append, so the buffers' "ids grow with
// index" invariant holds. The generators' own output order (largest first for the paper's algorithm, the
// grid order, ...) is kept by generateIceField and `icetank field`; floes read from a file keep the file's
// order in the world too (scenarios/scene/scene_builder.cpp).
#include "kernels/world/floes.hpp"

#include <cstdint>
#include <vector>

namespace icetank::icefield {

// 2 x 21-bit interleaved Morton code of (x, y) quantised over [lo, hi] (clamped).
std::uint64_t mortonCode2d(double x, double y, const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m);

// Permutation that sorts floes by the Morton code of their outline's box centre (ties: original order).
std::vector<std::size_t> spatialOrder(const std::vector<FloeSpec>& floes);

// Reorders `floes` (and `per_floe`, when it has one entry per floe) by spatialOrder.
void sortSpatially(std::vector<FloeSpec>& floes, std::vector<Eigen::Vector2d>& per_floe);

}  // namespace icetank::icefield
