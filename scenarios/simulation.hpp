#pragma once
// One simulation run: the World of a scenario and the time step of Metrikin Fig. 16, stage by stage:
//
//   external loads (gravity, fluid, thrust, DP, mooring)  kernels/
//   velocity integration (implicit gyroscopic term)       kernels/
//   broad phase -> narrow phase -> contacts               collision/
//   hull slicing -> crushing limits per contact            collision/, solver/
//   graph-coloured PGS (contacts, friction, joint)        solver/
//   position integration, split-impulse correction        kernels/, solver/
//   patch forces -> fracture batch -> compaction          fracture/
//   time series, snapshots, events                        io/
//
// This is also the embedding API (find_package(icetank)): load a scenario, attach a controller or set thrust,
// step, read state and loads.
#include "io/scenario.hpp"
#include "io/step_record.hpp"
#include "kernels/world/world.hpp"
#include "scenarios/scene_builder.hpp"
#include "scenarios/vessel_control/controller.hpp"

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace icetank {

struct SolverSettings;

// Thrown when the state blows up (NaN, energy runaway). The output written so far stays readable.
class SimulationDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SimulationOptions {
  std::string output_directory;   // "" : the scenario's <output><directory>
  bool write_output = true;       // false: no CSV/HDF5 (tests, embedding, benchmarks)
  std::int64_t steps = -1;        // -1: the scenario's
};

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario, const SimulationOptions& options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Advances one time step. Throws SimulationDiverged when the state blows up.
  void step();
  // Runs the remaining steps; `progress(step, steps)` is called after each one (may be empty).
  // `stop_requested` lets a signal handler end the run early with a readable output.
  void run(const std::function<void(std::int64_t, std::int64_t)>& progress = {},
           const volatile bool* stop_requested = nullptr);
  // Ends the output (flushes and closes files). Called by the destructor too.
  void finish();

  // Embedding: a user controller (replaces the built-in DP controller), or a direct thrust command that is
  // added to the vessel loads in every following step (vessel frame).
  void setController(std::shared_ptr<VesselController> controller);
  void setThrust(const ThrustCommand& thrust) { user_thrust_ = thrust; }

  const World& world() const;
  World& world();
  const Scenario& scenario() const { return scenario_; }
  const SceneInfo& sceneInfo() const { return info_; }
  const StepRecord& lastRecord() const { return record_; }
  const std::vector<FractureEvent>& fractureEvents() const { return events_; }
  std::int64_t stepsTotal() const { return steps_total_; }
  std::int64_t stepsDone() const;
  // Accumulated wall time per stage [s] (kStageNames order) and in total.
  const std::array<double, 8>& stageTimes() const { return stage_total_s_; }
  // FNV-1a hash of the floe and vessel state bits: equal runs give equal hashes.
  std::uint64_t stateHash() const;
  // Steps whose contact solve stopped at <solver_max_iterations> before meeting <solver_tolerance>.
  std::int64_t solverCappedSteps() const { return solver_capped_steps_; }
  const SolverSettings& solverSettings() const;

 private:
  struct Stages;   // the per-stage objects (broad phase, narrow phase, solver, ...)
  void applyExternalLoads(double dt);
  void recordVesselChannels();
  void checkDivergence();

  Scenario scenario_;
  SimulationOptions options_;
  SceneInfo info_;
  std::unique_ptr<Stages> stages_;
  std::shared_ptr<VesselController> controller_;
  ThrustCommand user_thrust_;
  StepRecord record_;
  std::vector<FractureEvent> events_;
  std::int64_t steps_total_ = 0;
  std::int64_t solver_capped_steps_ = 0;
  std::array<double, 8> stage_total_s_{};
  double speed_limit_mps_ = 50;
  bool finished_ = false;
};

}  // namespace icetank
