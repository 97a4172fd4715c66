#pragma once
// The stages of one time step (Metrikin 2014 Fig. 16), defined once: scenarios/step/simulation.cpp runs them in
// this order, StepRecord times them, the writers name their timing channels after them (/timings/NAME_s),
// the console and perf/ print them. Adding a stage: a name here before kStageCount, its block in
// Simulation::step() (docs/architecture.md, "How to add a stage"); every array follows kStageCount.
#include <array>
#include <cstddef>

namespace icetank {

// Index of a stage in kStageNames and in every per-stage array (StageTimes).
enum StageId : std::size_t {
  kStageExternalLoads = 0,   // gravity, fluid, thrust, mooring; velocity integration (Sec. 5.3, 5.6)
  kStageBroadPhase,          // AABB pairs (Sec. 5.1)
  kStageNarrowPhase,         // contact manifolds (Sec. 5.1)
  kStageCrushing,            // crushing limits and patches (Sec. 5.2)
  kStageSolve,               // multibody solve (Sec. 5.4)
  kStageIntegrate,           // positions and split-impulse correction (Sec. 5.6)
  kStageFracture,            // deferred fracture batch (Sec. 5.5)
  kStageOutput,              // time series and snapshots (Sec. 6.1)
  kStageCount
};

inline constexpr std::array<const char*, kStageCount> kStageNames = {
    "external_loads", "broad_phase", "narrow_phase", "crushing", "solve", "integrate", "fracture", "output"};
static_assert(kStageNames[kStageCount - 1] != nullptr, "every stage has a name");

// Wall time per stage [s], indexed by StageId.
using StageTimes = std::array<double, kStageCount>;

}  // namespace icetank
