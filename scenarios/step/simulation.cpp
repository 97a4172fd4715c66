#include "scenarios/step/simulation.hpp"

#include "collision/broad_phase.hpp"
#include "collision/contact_cache.hpp"
#include "collision/narrow_phase.hpp"
#include "fracture/fracture.hpp"
#include "fracture/sheet_loads.hpp"
#include "io/result_writer.hpp"
#include "kernels/assert.hpp"
#include "kernels/dynamics/external_loads.hpp"
#include "kernels/dynamics/integrate.hpp"
#include "kernels/math/fnv_hash.hpp"
#include "kernels/math/orientation.hpp"
#include "kernels/parallel.hpp"
#include "kernels/runtime.hpp"
#include "kernels/world/world_validation.hpp"
#include "scenarios/scene/reference_speed.hpp"
#include "scenarios/step/simulation_checkpoint.hpp"
#include "scenarios/step/simulation_stages.hpp"
#include "scenarios/step/vessel_contact_output.hpp"
#include "scenarios/vessel_control/carriage.hpp"
#include "scenarios/vessel_control/dp_controller.hpp"
#include "scenarios/vessel_control/mooring.hpp"
#include "solver/contact_solver.hpp"
#include "solver/prismatic_joint.hpp"
#include "solver/crushing_constraint.hpp"
#include "solver/energy.hpp"
#include "solver/hull_load_split.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>
#include <sstream>

namespace icetank {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
// The World validation pass after a stage, in validation builds only (kernels/assert.hpp); outside the timed
// span of the next stage, so stage timings stay those of the stage.
void validateAfter(const World& w, StageId stage) {
  if constexpr (kValidationBuild) validateWorld(w, kStageNames[stage]);
}
}  // namespace


Simulation::Simulation(const Scenario& scenario, const SimulationOptions& options)
    : scenario_(scenario), options_(options), stages_(std::make_unique<Stages>()) {
  Stages& s = *stages_;
  s.world = buildWorld(scenario_, info_);
  scenario_fingerprint_ = sceneFingerprint(scenario_, s.world);
  World& w = s.world;
  const SimulationType& type = scenario_.scene.type;
  steps_total_ = options_.steps >= 0 ? options_.steps : scenario_.simulation.steps;
  s.solver_settings = solverSettingsFrom(scenario_.simulation, referenceSpeed(scenario_));
  s.broad = BroadPhase(BroadPhase::optionsFrom(scenario_.simulation));
  s.fracture_settings = fractureSettingsFrom(scenario_.scene.ice);
  s.current0_mps = w.env.current_mps;

  if (RigidBody* vessel = w.vesselBody()) {
    // Crushing limits the ice loads whether or not fracture is on (<breakable>): with fracture off the floes
    // above the L_breakable size still crush against the hull (crushesAgainstHull, docs/crushing.md).
    if (vessel->fluid_mesh) {
      s.crushing = std::make_unique<CrushingConstraint>(*vessel);
      s.hull_regions = HullRegions::fromWaterline(s.crushing->slicer(), *vessel, 0.0);
    }
    if (type.kind == SimulationType::Kind::Towing && w.carriage >= 0)
      s.joints.push_back(makePrismaticJoint(w, rigidHandle(static_cast<std::size_t>(w.carriage)),
                                            rigidHandle(static_cast<std::size_t>(w.vessel)), info_.joint_point_m));
    if (type.kind == SimulationType::Kind::Dp) controller_ = std::make_shared<DpController>(type.dp);
    if (!type.mooring.empty()) s.mooring.emplace(type.mooring, vessel->position_m, vessel->orientation);
  }

  // Divergence guard: no body in an ice tank moves at many times the fastest speed the scenario sets up.
  double v_ref = w.env.current_mps.norm() + scenario_.scene.fluid.ice_initial_velocity_mps.norm() +
                 scenario_.scene.type.towing.speed_mps + scenario_.scene.vessel.initial_velocity_mps.norm();
  speed_limit_mps_ = std::max(20.0, 50.0 * v_ref);

  output_directory_ = options_.output_directory.empty() ? scenario_.output.directory : options_.output_directory;
  checkpoint_every_wall_s_ = options_.checkpoint_interval_wall_s >= 0 ? options_.checkpoint_interval_wall_s
                                                                      : scenario_.output.checkpoint_interval_wall_s;
  checkpoint_every_sim_s_ = options_.checkpoint_interval_sim_s >= 0 ? options_.checkpoint_interval_sim_s
                                                                    : scenario_.output.checkpoint_interval_sim_s;
  if (options_.restart) {
    loadState(*options_.restart);   // the World, the stages' caches and counters, then the output files
  } else if (options_.write_output) {
    const int threads = Runtime::instance() ? Runtime::instance()->threads() : 1;
    s.writer = std::make_unique<ResultWriter>(scenario_, output_directory_, threads);
    s.writer->writeSnapshot(w);   // the initial field, step 0
  }
  next_checkpoint_sim_s_ = w.time_s + checkpoint_every_sim_s_;
}

Simulation::~Simulation() {
  try {
    finish();
  } catch (...) {
    // A destructor never throws; the files are closed by the writer's own destructor.
  }
}

void Simulation::finish() {
  if (finished_) return;
  finished_ = true;
  Stages& s = *stages_;
  if (s.writer) {
    RunSummary sum;
    sum.steps = s.world.step;
    sum.simulated_time_s = s.world.time_s;
    for (double t : stage_total_s_) sum.wall_time_s += t;
    sum.final_floes = s.world.floes.size();
    sum.total_fractures = s.fractures_total;
    sum.solver_capped_steps = solver_capped_steps_;
    sum.solver_reference_speed_mps = s.solver_settings.reference_speed_mps;
    sum.solver_tolerance = s.solver_settings.tolerance;
    sum.solver_hull_tolerance = s.solver_settings.hull_tolerance;
    sum.solver_max_iterations = s.solver_settings.max_iterations;
    if (s.world.step < steps_total_) sum.status = "aborted at step " + std::to_string(s.world.step);
    s.writer->writeSummary(sum);
    s.writer->close();
  }
}

void Simulation::setController(std::shared_ptr<VesselController> controller) { controller_ = std::move(controller); }
const World& Simulation::world() const { return stages_->world; }
World& Simulation::world() { return stages_->world; }
std::int64_t Simulation::stepsDone() const { return stages_->world.step; }
const SolverSettings& Simulation::solverSettings() const { return stages_->solver_settings; }

void Simulation::applyExternalLoads(double dt) {
  Stages& s = *stages_;
  World& w = s.world;
  const SimulationType& type = scenario_.scene.type;
  // Curvilinear drift: the current turns at a constant rate about z.
  if (scenario_.scene.fluid.current_turn_rate_radps != 0) {
    const double a = scenario_.scene.fluid.current_turn_rate_radps * w.time_s;
    w.env.current_mps = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * s.current0_mps;
  }
  clearLoads(w);
  applyGravityAndFluid(w, dt);   // drag linearly implicit over the step (kernels/dynamics/fluid_forces.hpp)
  record_.thrust_force_N.setZero();
  record_.thrust_torque_Nm.setZero();
  record_.mooring_force_N.setZero();
  RigidBody* vessel = w.vesselBody();
  if (!vessel) return;
  Eigen::Vector3d f_body = Eigen::Vector3d::Zero(), t_body = Eigen::Vector3d::Zero();
  if (type.kind == SimulationType::Kind::FreeRunning) {
    f_body += type.thrust_force_N;
    t_body += type.thrust_torque_Nm;
  }
  if (controller_) {
    VesselMeasurement m;
    m.time_s = w.time_s;
    m.position_m = vessel->position_m;
    m.rpy_rad = rollPitchYaw(vessel->orientation);
    m.velocity_mps = vessel->velocity_mps;
    m.angular_velocity_radps = vessel->angular_velocity_radps;
    m.ice_force_N = record_.contact_force_N;
    m.ice_torque_Nm = record_.contact_torque_Nm;
    const ThrustCommand c = controller_->update(m, dt);
    // The DP loads act in the horizontal plane of the vessel: surge/sway along its heading, yaw about z.
    const double yaw = m.rpy_rad.z();
    const Eigen::Vector3d f_world(std::cos(yaw) * c.surge_N - std::sin(yaw) * c.sway_N,
                                  std::sin(yaw) * c.surge_N + std::cos(yaw) * c.sway_N, 0.0);
    const Eigen::Vector3d t_world(0, 0, c.yaw_Nm);
    applyExternalLoad(*vessel, f_world, t_world);
    record_.thrust_force_N += f_world;
    record_.thrust_torque_Nm += t_world;
  }
  f_body += Eigen::Vector3d(user_thrust_.surge_N, user_thrust_.sway_N, 0);
  t_body += Eigen::Vector3d(0, 0, user_thrust_.yaw_Nm);
  if (!f_body.isZero() || !t_body.isZero()) {
    applyThrust(*vessel, f_body, t_body);
    record_.thrust_force_N += vessel->orientation * f_body;
    record_.thrust_torque_Nm += vessel->orientation * t_body;
  }
  if (s.mooring) {
    const MooringLoad ml = s.mooring->load(vessel->position_m, vessel->orientation);
    applyExternalLoad(*vessel, ml.force_N, ml.torque_Nm);
    record_.mooring_force_N = ml.force_N;
  }
}

void Simulation::step() {
  Stages& s = *stages_;
  World& w = s.world;
  const double dt = scenario_.simulation.time_step_s;
  auto t0 = Clock::now();
  StageTimes stage{};

  // 1. External loads and velocity integration (Sec. 5.3, 5.6).
  applyExternalLoads(dt);
  if (w.carriage >= 0) {
    // Towing ends after the given distance (Sec. 4.2), braking over <stop_time_s> (vessel_control/carriage.hpp).
    RigidBody& c = w.bodies[static_cast<std::size_t>(w.carriage)];
    const double speed = c.velocity_mps.norm();
    if (speed > 0)
      c.velocity_mps *= carriageSpeedNext_mps(scenario_.scene.type.towing, s.towed_distance_m, speed, dt) / speed;
    s.towed_distance_m += c.velocity_mps.norm() * dt;
  }
  integrateVelocities(w, dt);
  stage[kStageExternalLoads] = seconds(t0, Clock::now());
  validateAfter(w, kStageExternalLoads);
  auto t1 = Clock::now();

  // 2. Collision detection (Sec. 5.1).
  for (RigidBody& b : w.bodies) b.updateAabb();   // the floes' boxes are the broad phase's own
  s.pairs = s.broad.findPairs(w);
  stage[kStageBroadPhase] = seconds(t1, Clock::now());
  validateAfter(w, kStageBroadPhase);
  auto t2 = Clock::now();
  s.narrow.computeContacts(w, s.pairs, s.contacts, &s.cache);
  record_.warm_started_contacts = s.narrow.stats().warm_started;
  stage[kStageNarrowPhase] = seconds(t2, Clock::now());
  validateAfter(w, kStageNarrowPhase);
  auto t3 = Clock::now();

  // 3. Ice crushing constraint (Sec. 5.2).
  s.patches.clear();
  if (s.crushing)
    s.crushing->apply(w, s.contacts, s.patches, scenario_.scene.ice, dt, scenario_.simulation.seed, w.step);
  // Pieces that the hull presses on the level ice load it like the hull (fracture/sheet_loads.hpp).
  if (s.crushing) addSheetLoadPatches(w, s.contacts, s.patches, s.fracture_settings, dt);
  stage[kStageCrushing] = seconds(t3, Clock::now());
  validateAfter(w, kStageCrushing);
  auto t4 = Clock::now();

  // 4. Multibody solve (Sec. 5.4).
  const SolverStats stats = s.solver.solveVelocities(w, s.contacts, s.joints, s.solver_settings, dt);
  stage[kStageSolve] = seconds(t4, Clock::now());
  validateAfter(w, kStageSolve);
  auto t5 = Clock::now();

  // 5. Position update and split-impulse correction (Sec. 5.6).
  integratePositions(w, dt);
  s.solver.correctPositions(w, s.contacts, s.joints, s.solver_settings, dt);
  s.cache.store(w, s.contacts);
  w.time_s += dt;
  w.step += 1;
  stage[kStageIntegrate] = seconds(t5, Clock::now());
  validateAfter(w, kStageIntegrate);
  auto t6 = Clock::now();

  // Loads of this step for the output, before fracture renumbers floes.
  record_.time_s = w.time_s;
  record_.step = w.step;
  record_.contacts = s.contacts.size();
  last_manifolds_ = s.contacts.manifold_count;
  record_.patches = static_cast<std::int64_t>(s.patches.patches.size());
  record_.solver_iterations = stats.iterations;
  record_.solver_residual = stats.residual_mps;
  record_.solver_vessel_residual = stats.vessel_residual_mps;
  record_.solver_error = stats.error_estimate;
  record_.solver_converged = stats.converged;
  if (!stats.converged) ++solver_capped_steps_;
  recordVesselChannels();
  // The vessel's contacts of a snapshot step (and of every step when asked), before fracture renumbers the
  // floes (issue 17).
  if (s.writer) {
    const bool snapshot = s.writer->snapshotDue(w.step), every = s.writer->vesselContactsEveryStep();
    if (snapshot || every) {
      VesselContactRecord contacts = collectVesselContacts(w, s.contacts, dt);
      if (every) s.writer->addStepVesselContacts(w.step, contacts);
      if (snapshot) s.writer->setVesselContacts(w.step, std::move(contacts));
    }
  }

  // 6. Fracture as one deferred batch (Sec. 5.5).
  record_.fractures = 0;
  if (s.crushing && !s.patches.patches.empty()) {
    accumulatePatchForces(s.contacts, dt, s.patches);
    FractureResult fr = computeFractures(w, s.patches, s.fracture_settings, dt, scenario_.simulation.seed, w.step);
    applyFractures(w, fr);
    record_.fractures = static_cast<std::int64_t>(fr.events.size());
    s.fractures_total += record_.fractures;
    if (s.writer && !fr.events.empty()) s.writer->writeFractureEvents(fr.events);
    events_.insert(events_.end(), fr.events.begin(), fr.events.end());
  }
  record_.floes = w.floes.size();
  stage[kStageFracture] = seconds(t6, Clock::now());
  validateAfter(w, kStageFracture);
  auto t7 = Clock::now();

  record_.kinetic_energy_J = kineticEnergy(w);
  checkDivergence();

  // 7. Output.
  if (s.writer) {
    // A step's output time is known only after its row is written: each row carries the previous step's
    // (row 1 holds 0), so /timings/output_s sums to the run's output time less the last step's.
    record_.stage_time_s = stage;
    record_.stage_time_s[kStageOutput] = s.last_output_s;
    s.writer->writeStep(record_);
    if (s.writer->snapshotDue(w.step)) s.writer->writeSnapshot(w);
  }
  auto t8 = Clock::now();
  stage[kStageOutput] = seconds(t7, t8);
  s.last_output_s = stage[kStageOutput];
  record_.stage_time_s = stage;
  for (std::size_t k = 0; k < kStageCount; ++k) stage_total_s_[k] += stage[k];
}

void Simulation::recordVesselChannels() {
  Stages& s = *stages_;
  World& w = s.world;
  const RigidBody* vessel = w.vesselBody();
  if (!vessel) return;
  const double dt = scenario_.simulation.time_step_s;
  vesselContactLoad(w, s.contacts, dt, record_.contact_force_N, record_.contact_torque_Nm);
  std::int64_t vc = 0;
  const BodyHandle vh = rigidHandle(static_cast<std::size_t>(w.vessel));
  for (std::int64_t k = 0; k < s.contacts.size(); ++k)
    if (s.contacts.body_a(k) == vh || s.contacts.body_b(k) == vh) ++vc;
  record_.vessel_contacts = vc;
  const HullLoadSplit split = splitHullLoad(w, s.contacts, s.hull_regions, dt);
  record_.ice_load_sheet_N = split.sheet_N;
  record_.ice_load_pieces_N = split.pieces_N;
  record_.ice_load_submerged_N = split.submerged_N;
  record_.ice_load_limited_N = split.limited_N;
  record_.ice_load_bow_N = split.bow_N;
  record_.ice_load_shoulder_N = split.shoulder_N;
  record_.ice_load_side_N = split.side_N;
  record_.ice_load_bottom_N = split.bottom_N;
  record_.joint_force_N.setZero();
  record_.joint_torque_Nm.setZero();
  record_.hull_torque_Nm.setZero();
  if (!s.joints.empty()) {
    const PrismaticJoint& j = s.joints.front();
    record_.joint_force_N = j.reaction_force_N;
    record_.hull_torque_Nm = j.reaction_torque_Nm;   // about the centre of mass (hull-load convention)
    // Carriage-joint convention of Sec. 6.1: tau_joint + (r_CoM - r_joint) x f_joint.
    record_.joint_torque_Nm = jointChannelTorque(j, w);
  }
  record_.position_m = vessel->position_m;
  record_.rpy_rad = rollPitchYaw(vessel->orientation);
  record_.velocity_mps = vessel->velocity_mps;
  record_.angular_velocity_radps = vessel->angular_velocity_radps;
  record_.rpy_rates_radps = rollPitchYawRates(vessel->orientation, vessel->angular_velocity_radps);
}

void Simulation::checkDivergence() {
  const World& w = stages_->world;
  const FloeBuffers& f = w.floes;
  const auto v = f.velocity_mps;
  const auto p = f.position_m;
  const double limit2 = speed_limit_mps_ * speed_limit_mps_;
  // First offending floe index (or -1), found with an ordered reduction so the report is deterministic.
  const std::int64_t bad = parallelReduceOrdered<std::int64_t>(
      "icetank::check::divergence", f.size(), -1,
      [=](Index b, Index e) -> std::int64_t {
        for (Index i = b; i < e; ++i) {
          const double s2 = v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2);
          if (!(s2 <= limit2) || !std::isfinite(p(i, 0) + p(i, 1) + p(i, 2))) return i;
        }
        return -1;
      },
      [](std::int64_t a, std::int64_t b) { return a >= 0 ? a : b; });
  std::ostringstream why;
  if (bad >= 0) {
    why << "floe " << f.id(bad) << " has speed " << load3(v, bad).norm() << " m/s at position ("
        << p(bad, 0) << ", " << p(bad, 1) << ", " << p(bad, 2) << ") m; the limit is " << speed_limit_mps_ << " m/s";
  }
  if (w.vessel >= 0) {
    const RigidBody* vessel = &w.bodies[static_cast<std::size_t>(w.vessel)];
    const double sp = vessel->velocity_mps.norm();
    if (!std::isfinite(sp) || sp > speed_limit_mps_ || !vessel->position_m.allFinite())
      why << "vessel has speed " << sp << " m/s; the limit is " << speed_limit_mps_ << " m/s";
  }
  if (!std::isfinite(record_.kinetic_energy_J)) why << " kinetic energy is not finite";
  const std::string msg = why.str();
  if (!msg.empty()) {
    std::ostringstream full;
    full << "simulation diverged at step " << w.step << " (t = " << w.time_s << " s): " << msg
         << ". Try a smaller <time_step_s>, a larger <solver_max_iterations>, or check the vessel's mass and meshes.";
    throw SimulationDiverged(full.str());
  }
}

void Simulation::run(const std::function<void(std::int64_t, std::int64_t)>& progress, const volatile bool* stop) {
  while (stages_->world.step < steps_total_) {
    if (stop && *stop) break;
    step();
    if (progress) progress(stages_->world.step, steps_total_);
    if (stages_->world.step < steps_total_) checkpointIfDue();
  }
}

std::uint64_t Simulation::stateHash() const {
  const World& w = stages_->world;
  Fnv1a64 hash;
  auto mix = [&](const void* data, std::size_t n) { hash.mix(data, n); };
  const std::int64_t n = w.floes.size();
  mix(&n, sizeof n);
  for (std::int64_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      mix(&w.floes.position_m(i, c), sizeof(double));
      mix(&w.floes.velocity_mps(i, c), sizeof(double));
    }
    mix(&w.floes.id(i), sizeof(FloeId));
  }
  for (const RigidBody& b : w.bodies) {
    mix(b.position_m.data(), 3 * sizeof(double));
    mix(b.velocity_mps.data(), 3 * sizeof(double));
    mix(b.orientation.coeffs().data(), 4 * sizeof(double));
  }
  return hash.value;
}

}  // namespace icetank
