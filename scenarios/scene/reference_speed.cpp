#include "scenarios/scene/reference_speed.hpp"

#include <algorithm>
#include <cmath>

namespace icetank {

double referenceSpeed(const Scenario& scenario) {
  const SimulationSettings& sim = scenario.simulation;
  if (sim.solver_reference_speed_mps > 0) return sim.solver_reference_speed_mps;
  const SceneSettings& scene = scenario.scene;
  double v = std::abs(scene.type.towing.speed_mps);
  v = std::max(v, scene.vessel.initial_velocity_mps.norm());
  v = std::max(v, scene.fluid.current_mps.norm());
  v = std::max(v, scene.fluid.ice_initial_velocity_mps.norm());
  const double h_m = std::max(scene.ice.thickness_m.value, 1e-3);
  const double froude_mps = 0.1 * std::sqrt(scene.gravity_mps2.norm() * h_m);
  return std::max(v, froude_mps);
}

}  // namespace icetank
