#pragma once
// The speed scale of a scene, against which the contact solver's error control measures its velocity
// corrections (docs/solver.md, "Iteration and residual"). A relative tolerance then means the same in a 1:40
// model test and at full scale: Froude scaling multiplies every speed of the scene by sqrt(lambda), and the
// reference speed with them.
#include "kernels/types/scenario.hpp"

namespace icetank {

// <solver_reference_speed_mps> when given; otherwise the fastest speed the scenario sets up (carriage, the
// vessel's initial speed, the current, the ice's initial drift), but at least 0.1 sqrt(g h) for the mean ice
// thickness h: a Froude speed of the ice that scales like the others, so a scene at rest (a pile settling,
// a vessel starting from zero) still gets a finite, scale-consistent tolerance.
double referenceSpeed(const Scenario& scenario);

}  // namespace icetank
