#pragma once
// Builds the World of a scenario (Metrikin Sec. 4: boundaries, fluid, vessel, carriage, ice field), in the
// paper's order. Meshes and mass properties come from io/ and kernels/, ice fields from scenarios/icefield.
#include "kernels/types/scenario.hpp"
#include "kernels/world/world.hpp"

#include <string>

namespace icetank {

struct SceneInfo {
  double vessel_mass_kg = 0;
  Eigen::Vector3d vessel_inertia_kgm2 = Eigen::Vector3d::Zero();
  double vessel_displacement_m3 = 0;        // submerged volume at the initial pose
  Eigen::Vector3d joint_point_m = Eigen::Vector3d::Zero();   // towing: the prismatic joint's world point
  std::string field_summary;                // ice field statistics, for the console and the output
  double field_concentration = 0;
  double field_generation_s = 0;
};

// Creates the world: environment, contact table, materials, tank walls, vessel (and carriage for towing),
// ice field. Throws InputError for inconsistent input found while building (e.g. a vessel that sinks).
// This is the one validation pass of a run's set-up: Simulation and `icetank check` both call it, so that
// check refuses exactly what run refuses before its first step.
World buildWorld(const Scenario& scenario, SceneInfo& info);

}  // namespace icetank
