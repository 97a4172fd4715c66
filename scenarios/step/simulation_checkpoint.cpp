// Checkpoint and restart of a Simulation (simulation_checkpoint.hpp lists what is saved and why).
#include "scenarios/step/simulation_checkpoint.hpp"

#include "kernels/types/input_error.hpp"
#include "io/scenario_reader.hpp"
#include "kernels/math/fnv_hash.hpp"
#include "kernels/runtime.hpp"
#include "kernels/world/world_state.hpp"
#include "scenarios/step/simulation.hpp"
#include "scenarios/step/simulation_stages.hpp"

#include <array>
#include <chrono>
#include <filesystem>

namespace icetank {

namespace fs = std::filesystem;

namespace {

void putVec3(StateWriter& out, const Eigen::Vector3d& v) { out.put(std::array<double, 3>{v.x(), v.y(), v.z()}); }
Eigen::Vector3d getVec3(StateReader& in) {
  const auto a = in.get<std::array<double, 3>>();
  return {a[0], a[1], a[2]};
}

void mixVec3(Fnv1a64& h, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) h.mixValue(v[k]);
}

}  // namespace

std::string scenarioBaseDirectory(const Scenario& scenario) {
  const std::string& p = scenario.source_path;
  if (p.empty() || p.rfind("builtin:", 0) == 0) return fs::absolute(".").lexically_normal().string();
  return fs::absolute(fs::path(p).parent_path()).lexically_normal().string();
}

Scenario checkpointScenario(const Checkpoint& checkpoint, const std::string& checkpoint_path) {
  const CheckpointHeader& h = checkpoint.header;
  try {
    return readScenarioText(h.scenario_text, h.scenario_path, h.scenario_base_dir);
  } catch (const InputError& e) {
    throw InputError(checkpoint_path, "checkpoint",
                     std::string("its scenario no longer reads (a mesh or floe file moved or changed?): ") + e.what());
  }
}

std::uint64_t sceneFingerprint(const Scenario& scenario, const World& w) {
  Fnv1a64 h;
  h.mix(scenario.source_text.data(), scenario.source_text.size());
  const FloeBuffers& f = w.floes;
  h.mixValue(f.size());
  for (std::int64_t i = 0; i < f.size(); ++i) {
    for (int c = 0; c < 3; ++c) h.mixValue(f.position_m(i, c));
    h.mixValue(f.thickness_m(i));
    h.mixValue(f.mass_kg(i));
  }
  const std::int64_t vertices = f.size() > 0 ? f.vertex_offset(f.size()) : 0;
  for (std::int64_t k = 0; k < vertices; ++k) {
    h.mixValue(f.vertices_m(k, 0));
    h.mixValue(f.vertices_m(k, 1));
  }
  for (const RigidBody& b : w.bodies) {
    mixVec3(h, b.position_m);
    h.mixValue(b.mass_kg);
    mixVec3(h, b.inertia_body_kgm2);
    if (b.fluid_mesh)
      for (const auto& v : b.fluid_mesh->vertices_m) mixVec3(h, v);
    for (const ConvexPolyhedron& piece : b.collision_pieces)
      for (const auto& v : piece.vertices_m) mixVec3(h, v);
  }
  for (const LevelIce& sheet : w.level_ice)
    for (const auto& v : sheet.outline_m) {
      h.mixValue(v.x());
      h.mixValue(v.y());
    }
  return h.value;
}

std::string Simulation::checkpointPath() const {
  if (scenario_.output.checkpoint_file.empty() || !stages_->writer) return "";
  return (fs::path(output_directory_) / scenario_.output.checkpoint_file).string();
}

std::vector<unsigned char> Simulation::saveState() {
  Stages& s = *stages_;
  StateWriter out;
  saveWorldState(out, s.world);
  s.cache.saveState(out);
  s.narrow.saveState(out);
  s.solver.saveState(out);
  out.section("joints");
  out.put(static_cast<std::uint64_t>(s.joints.size()));
  for (const PrismaticJoint& j : s.joints) {
    out.putArray(j.impulse.data(), 5);
    putVec3(out, j.reaction_force_N);
    putVec3(out, j.reaction_torque_Nm);
    putVec3(out, j.joint_point_m);
  }
  out.section("controller");
  out.put(static_cast<std::uint8_t>(controller_ ? 1 : 0));
  if (controller_ && !controller_->saveState(out))
    throw StateStreamError("the vessel controller cannot save its state");
  out.section("simulation");
  out.put(steps_total_);
  out.put(s.towed_distance_m);
  out.put(s.fractures_total);
  out.put(solver_capped_steps_);
  out.put(stage_total_s_);
  out.put(std::array<double, 3>{user_thrust_.surge_N, user_thrust_.sway_N, user_thrust_.yaw_Nm});
  putVec3(out, record_.contact_force_N);   // what the controller measures at the start of the next step
  putVec3(out, record_.contact_torque_Nm);
  out.putString(fs::absolute(output_directory_).lexically_normal().string());
  out.put(static_cast<std::uint8_t>(s.writer ? 1 : 0));
  if (s.writer) s.writer->saveState(out);
  return std::move(out.bytes());
}

void Simulation::loadState(const Checkpoint& checkpoint) {
  Stages& s = *stages_;
  const std::string& file = options_.restart_path;   // for messages
  if (checkpoint.header.scenario_fingerprint != scenario_fingerprint_)
    throw InputError(file, "checkpoint",
                     "it was written for another scenario (its fingerprint differs from that of '" +
                         scenario_.source_path + "': the XML, a mesh, a floe file or a sweep parameter changed)");
  try {
    StateReader in(checkpoint.payload.data(), checkpoint.payload.size());
    loadWorldState(in, s.world);
    s.cache.loadState(in);
    s.narrow.loadState(in);
    s.solver.loadState(in);
    in.section("joints");
    if (in.get<std::uint64_t>() != s.joints.size()) in.fail("the joints are not the scenario's");
    for (PrismaticJoint& j : s.joints) {
      in.getArray(j.impulse.data(), 5);
      j.reaction_force_N = getVec3(in);
      j.reaction_torque_Nm = getVec3(in);
      j.joint_point_m = getVec3(in);
    }
    in.section("controller");
    const bool had_controller = in.get<std::uint8_t>() != 0;
    if (had_controller != static_cast<bool>(controller_)) in.fail("the vessel controller is not the scenario's");
    if (controller_) controller_->loadState(in);
    in.section("simulation");
    const auto steps_total = in.get<std::int64_t>();
    if (options_.steps < 0) steps_total_ = steps_total;
    in.get(s.towed_distance_m);
    in.get(s.fractures_total);
    in.get(solver_capped_steps_);
    in.get(stage_total_s_);
    const auto thrust = in.get<std::array<double, 3>>();
    user_thrust_ = {thrust[0], thrust[1], thrust[2]};
    record_.contact_force_N = getVec3(in);
    record_.contact_torque_Nm = getVec3(in);
    const std::string dir = in.getString();
    if (options_.output_directory.empty()) output_directory_ = dir;
    const bool had_writer = in.get<std::uint8_t>() != 0;
    if (had_writer && options_.write_output) {
      const int threads = Runtime::instance() ? Runtime::instance()->threads() : 1;
      s.writer = std::make_unique<ResultWriter>(scenario_, output_directory_, threads, in);
    }
  } catch (const StateStreamError& e) {
    throw InputError(file, "checkpoint", std::string("does not fit this scenario: ") + e.what());
  }
  if (s.world.step != checkpoint.header.step)
    throw InputError(file, "checkpoint", "its header says step " + std::to_string(checkpoint.header.step) +
                                             ", its state step " + std::to_string(s.world.step));
}

bool Simulation::writeCheckpoint(std::string* why_not) {
  auto refuse = [&](const std::string& why) {
    if (why_not) *why_not = why;
    return false;
  };
  const std::string path = checkpointPath();
  if (path.empty())
    return refuse(stages_->writer ? "the scenario sets no <checkpoint_file>" : "the run writes no output");
  const auto t0 = std::chrono::steady_clock::now();
  CheckpointHeader header;
  header.build_id = checkpointBuildId();
  header.scenario_fingerprint = scenario_fingerprint_;
  header.step = stages_->world.step;
  header.time_s = stages_->world.time_s;
  header.scenario_path = scenario_.source_path;
  header.scenario_text = scenario_.source_text;
  header.scenario_base_dir = scenarioBaseDirectory(scenario_);
  std::vector<unsigned char> payload;
  try {
    payload = saveState();
    writeCheckpointFile(path, header, payload);
  } catch (const StateStreamError& e) {   // a controller set by the program that cannot save itself
    return refuse(e.what());
  } catch (const std::runtime_error& e) {   // the file system: full, read-only, gone
    return refuse(e.what());
  }
  last_checkpoint_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  last_checkpoint_bytes_ = payload.size();
  last_checkpoint_wall_ = std::chrono::steady_clock::now();
  ++checkpoints_written_;
  return true;
}

void Simulation::checkpointIfDue() {
  const bool by_wall = checkpoint_every_wall_s_ > 0 &&
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_wall_).count() >=
                           checkpoint_every_wall_s_;
  // The clock is a sum of time steps, so it passes 5 s at 4.99999...: half a step of slack keeps the
  // checkpoints on the steps an engineer expects (every 500 steps of 0.01 s for 5 s).
  const double now_s = stages_->world.time_s + 0.5 * scenario_.simulation.time_step_s;
  const bool by_sim = checkpoint_every_sim_s_ > 0 && now_s >= next_checkpoint_sim_s_;
  if (!by_wall && !by_sim) return;
  if (by_sim)
    while (next_checkpoint_sim_s_ <= now_s) next_checkpoint_sim_s_ += checkpoint_every_sim_s_;
  // A checkpoint that cannot be written does not end the run: it is reported once and not tried again.
  if (!writeCheckpoint(&checkpoint_problem_)) checkpoint_every_wall_s_ = checkpoint_every_sim_s_ = 0;
}

}  // namespace icetank
