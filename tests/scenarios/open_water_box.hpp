#pragma once
// The open-water test scene shared by the scenario suites: a 100 x 20 m box hull at 8 m draft in a large
// empty tank (walls far away), no ice. Callers set the simulation type and the time step they need.
#include "kernels/types/scenario.hpp"

namespace icetank::test {

inline Scenario openWaterBox(double time_step_s = 0.05) {
  Scenario sc;
  sc.simulation.time_step_s = time_step_s;
  sc.scene.tank.length_m = 4000;
  sc.scene.tank.width_m = 400;
  sc.scene.tank.depth_m = 40;
  sc.scene.vessel.present = true;
  sc.scene.vessel.builtin_hull = "box";
  sc.scene.vessel.builtin_parameters = {{"length_m", 100}, {"beam_m", 20}, {"draft_m", 8}, {"depth_m", 14}};
  // Mesh origin on the waterline; the uniform-density CoG of the closed box sits at z = (-8 + 6) / 2.
  sc.scene.vessel.initial_position_m = {500, 0, -1};
  sc.scene.ice.breakable = false;
  return sc;
}

}  // namespace icetank::test
