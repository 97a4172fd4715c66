#pragma once
// The fracture benchmark scene (perf/fracture_bench, perf/gate): breakable floes with loaded crushing
// patches, as the fracture batch sees them after a solve, without running a simulation.
//
// Floes of 8-14 m (h = 0.5 m, R_bending ~ 3.7 m; a notched pentagon, so splitting meets a concave outline) on
// a 20 m grid; each carries patches on its bottom edge with vertical loads between 0.3 and 4 times the
// bending load P* of PHYSICS.md §2, so one batch mixes no fracture, splitting and bending. Deterministic.
#include "kernels/world/world.hpp"
#include "solver/crushing_patches.hpp"

namespace icetank {

struct FractureBenchOptions {
  int floes = 1000;
  int columns = 0;                 // of the grid; 0: ceil(sqrt(floes))
  int two_patches_every = 4;       // every k-th floe gets a second patch (0: one patch each)
  bool drift = true;               // random horizontal velocities up to 0.2 m/s (children inherit them)
};

// Fills `world` (floes, water, the ice material) and `patches` (cleared first).
void makeFractureBenchScene(const FractureBenchOptions& options, World& world, CrushingPatches& patches);

}  // namespace icetank
