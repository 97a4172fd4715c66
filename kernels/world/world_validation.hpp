#pragma once
// The World validation pass (issue 19; Box2D's b2ValidateSolverSets plays the same part): the invariants
// every stage of the step relies on and none re-checks in Release.
//
//   floes: count within capacity; ids unique and below nextId(); vertex_offset starts at 0, rises by >= 3
//          per floe and stays inside vertices_m; piece_offset and piece_vertex_offset the same for pieces
//          (a concave floe has >= 1 piece, a convex one none); each convex piece (the outline of a convex
//          floe, each listed piece of a concave one) convex and counter-clockwise (kernels/geometry/polygon);
//          position, orientation, velocity, angular velocity, mass, inverse mass and inertia finite, masses
//          and inverse masses >= 0; material an index into World::ice_materials.
//   rigid bodies: pose and velocities finite, masses >= 0; level ice sheets: convex CCW pieces.
//
// Simulation::step() runs it after every stage in validation builds only (kValidationBuild,
// kernels/assert.hpp): it is O(N log N) with allocations and costs as much as a stage. Tests may call it in
// any build. It reads only; the first broken invariant throws WorldInvariantError naming the stage, the floe
// id (or body index) and the invariant.
#include "kernels/world/world.hpp"

#include <stdexcept>
#include <string>

namespace icetank {

// A broken World invariant: a bug in the stage named in the message, not bad input.
class WorldInvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// Checks the invariants above; `after_stage` names the stage that ran last (kStageNames) for the message.
void validateWorld(const World& world, const char* after_stage);

}  // namespace icetank
