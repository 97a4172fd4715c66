#pragma once
// The stage objects of a Simulation (private to scenarios/step/simulation*.cpp): they keep buffers and caches
// from step to step, and what of them a checkpoint saves is listed in scenarios/step/simulation_checkpoint.cpp.
#include "collision/broad_phase.hpp"
#include "collision/contact_cache.hpp"
#include "collision/narrow_phase.hpp"
#include "fracture/fracture.hpp"
#include "io/result_writer.hpp"
#include "scenarios/step/simulation.hpp"
#include "scenarios/vessel_control/mooring.hpp"
#include "solver/contact_solver.hpp"
#include "solver/crushing_constraint.hpp"
#include "solver/hull_load_split.hpp"
#include "solver/prismatic_joint.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace icetank {

struct Simulation::Stages {
  World world;
  BroadPhase broad;
  NarrowPhase narrow;
  ContactCache cache;
  ContactBuffers contacts;
  PairView pairs;  // the broad phase's pairs of this step (its buffer, valid until its next call)
  std::unique_ptr<CrushingConstraint> crushing;
  HullRegions hull_regions;   // fixed in the vessel's body frame (from the initial water line)
  CrushingPatches patches;
  ContactSolver solver;
  SolverSettings solver_settings;
  std::vector<PrismaticJoint> joints;
  FractureSettings fracture_settings;
  std::optional<MooringSpread> mooring;
  std::unique_ptr<ResultWriter> writer;
  double towed_distance_m = 0;
  Eigen::Vector3d current0_mps = Eigen::Vector3d::Zero();
  std::int64_t fractures_total = 0;
  double last_output_s = 0;   // wall time of the previous step's output stage (see step(), 7.)
};

}  // namespace icetank
