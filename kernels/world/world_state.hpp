#pragma once
// The part of a World that changes while it is simulated, as a checkpoint section (kernels/state_stream.hpp):
// the floes (all of them: fracture replaces and renumbers them), the pose, velocity and loads of every rigid
// body, the outlines of the level ice sheets, the clock and the current. What set-up derives from the
// scenario (meshes, mass properties, materials, contact properties) is not stored: a restart builds the
// World from the same scenario and then loads this over it, and the counts must match.
#include "kernels/state_stream.hpp"
#include "kernels/world/world.hpp"

namespace icetank {

void saveWorldState(StateWriter& out, const World& world);
// Throws StateStreamError when the stream does not fit `world` (other bodies or sheets than it has).
void loadWorldState(StateReader& in, World& world);

}  // namespace icetank
