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
#include "io/checkpoint_file.hpp"
#include "kernels/types/scenario.hpp"
#include "kernels/types/step_record.hpp"
#include "kernels/world/world.hpp"
#include "scenarios/scene/scene_builder.hpp"
#include "scenarios/vessel_control/controller.hpp"

#include <chrono>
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
  std::string output_directory;   // "" : the scenario's <output><directory> (on restart: the checkpointed run's)
  bool write_output = true;       // false: no CSV/HDF5 (tests, embedding, benchmarks)
  std::int64_t steps = -1;        // -1: the scenario's (on restart: the checkpointed run's)
  // Continue from this checkpoint (scenarios/step/simulation_checkpoint.hpp). The scenario must be the one it
  // was written for (checkpointScenario gives it); the output files of that run are continued.
  std::shared_ptr<const Checkpoint> restart;
  std::string restart_path;                 // the checkpoint's file, for messages
  double checkpoint_interval_wall_s = -1;   // -1: the scenario's <checkpoint_interval_wall_s>; 0: none
  double checkpoint_interval_sim_s = -1;    // -1: the scenario's <checkpoint_interval_sim_s>; 0: none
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
  // `stop_requested` lets a signal handler end the run early with a readable output. Checkpoints are written
  // at the intervals of the options or the scenario.
  void run(const std::function<void(std::int64_t, std::int64_t)>& progress = {},
           const volatile bool* stop_requested = nullptr);
  // Writes a checkpoint of the current state (between steps) to checkpointPath(), atomically; flushes the
  // output first so that the checkpoint and the files agree. Returns false, with the reason in `why_not`,
  // when none can be written (no checkpoint file configured, no output, a controller that cannot be saved).
  bool writeCheckpoint(std::string* why_not = nullptr);
  std::string checkpointPath() const;   // "" when the scenario has no <checkpoint_file> or there is no output
  std::int64_t checkpointsWritten() const { return checkpoints_written_; }
  double lastCheckpointSeconds() const { return last_checkpoint_s_; }   // wall time of the last write [s]
  std::uint64_t lastCheckpointBytes() const { return last_checkpoint_bytes_; }   // of the state payload
  // Why the periodic checkpoints stopped ("" while they work): they never end a run.
  const std::string& checkpointProblem() const { return checkpoint_problem_; }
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
  // Accumulated wall time per stage [s], indexed by StageId (kernels/types/stages.hpp).
  const StageTimes& stageTimes() const { return stage_total_s_; }
  // FNV-1a hash of the floe and vessel state bits: equal runs give equal hashes.
  std::uint64_t stateHash() const;
  // Steps whose contact solve stopped at <solver_max_iterations> before meeting <solver_tolerance>.
  std::int64_t solverCappedSteps() const { return solver_capped_steps_; }
  // Contact manifolds (convex piece pairs in contact) of the last step; lastRecord().contacts counts points.
  std::int64_t lastManifolds() const { return last_manifolds_; }
  const SolverSettings& solverSettings() const;

 private:
  struct Stages;   // the per-stage objects (broad phase, narrow phase, solver, ...)
  void applyExternalLoads(double dt);
  void recordVesselChannels();
  void checkDivergence();
  std::vector<unsigned char> saveState();
  void loadState(const Checkpoint& checkpoint);
  void checkpointIfDue();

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
  std::int64_t last_manifolds_ = 0;
  StageTimes stage_total_s_{};
  double speed_limit_mps_ = 50;
  bool finished_ = false;
  std::string output_directory_;              // where the files (and checkpoints) go
  std::uint64_t scenario_fingerprint_ = 0;    // of the scenario text and the World it built (at step 0)
  double checkpoint_every_wall_s_ = 0, checkpoint_every_sim_s_ = 0;
  double next_checkpoint_sim_s_ = 0;
  std::chrono::steady_clock::time_point last_checkpoint_wall_ = std::chrono::steady_clock::now();
  std::int64_t checkpoints_written_ = 0;
  double last_checkpoint_s_ = 0;
  std::uint64_t last_checkpoint_bytes_ = 0;
  std::string checkpoint_problem_;
};

}  // namespace icetank
