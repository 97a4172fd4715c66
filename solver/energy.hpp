#pragma once
// Kinetic energy of all dynamic bodies: the conservation checks of the tests and the per-step counter that
// flags an energy runaway.
#include "kernels/world/world.hpp"

namespace icetank {

// Sum of 1/2 m v^2 + 1/2 w^T I w over dynamic floes and rigid bodies [J], in a fixed order.
double kineticEnergy(const World& world);

}  // namespace icetank
