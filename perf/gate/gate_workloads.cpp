// Regression-gate workloads (issue 7): one tiny, fixed workload per stage, each measured alone under
// `valgrind --tool=callgrind --instr-atstart=no` so that only the measured region is counted. Instruction
// counts, unlike wall time, repeat on a loaded shared 2-core machine; perf/gate/run_gate.sh compares them
// with perf/gate/baseline.txt.
//
//   gate_workloads [--stage NAME] [--list]
//
// Without valgrind the client requests are no-ops and the driver prints wall times only (a smoke run).
// Every stage ends with CALLGRIND_DUMP_STATS_AT(name): one callgrind dump per stage, named after it.
// The scenes are the stage benchmarks' scenes (perf/*_bench.cpp) at a few hundred floes, 1 thread.
#include "collision/broad_phase.hpp"
#include "collision/contact_cache.hpp"
#include "collision/hull_slicer.hpp"
#include "fracture/fracture.hpp"
#include "io/result_writer.hpp"
#include "kernels/dynamics/fluid_forces.hpp"
#include "kernels/math/orientation.hpp"
#include "kernels/parallel.hpp"
#include "kernels/random.hpp"
#include "kernels/runtime.hpp"
#include "collision/narrow_phase.hpp"
#include "scenarios/bench/bench_fracture_scene.hpp"
#include "scenarios/bench/bench_jammed_scene.hpp"
#include "scenarios/bench/bench_scenes.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/scene/hulls.hpp"
#include "scenarios/icefield/ice_field.hpp"
#include "scenarios/step/simulation.hpp"
#include "scenarios/step/simulation_checkpoint.hpp"
#include "solver/contact_solver.hpp"
#include "solver/detail/neighbour_contacts.hpp"
#include "tests/solver/test_crushing_meshes.hpp"

#include <valgrind/callgrind.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

using namespace icetank;

namespace {

// Brackets the measured region: instrumentation on, counters zeroed; at the end one dump named `stage`.
class Measured {
 public:
  explicit Measured(const char* stage) : stage_(stage), t0_(std::chrono::steady_clock::now()) {
    CALLGRIND_START_INSTRUMENTATION;
    CALLGRIND_ZERO_STATS;
  }
  ~Measured() {
    CALLGRIND_DUMP_STATS_AT(stage_);
    CALLGRIND_STOP_INSTRUMENTATION;
    const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::printf("gate_stage=%s wall_ms=%.3f\n", stage_, ms);
  }
 private:
  const char* stage_;
  std::chrono::steady_clock::time_point t0_;
};

// The broad/narrow-phase scene: makeBenchmarkField (as in perf/broad_phase_bench) with the box vessel 10 m
// into the field, so the hull pairs are exercised too.
World contactScene(std::int64_t floes) {
  World w = makeBenchmarkField(floes, 0.75, 5, 20, 1.0, 1);
  addBoxVessel(w, 1.0, 10.0);
  return w;
}

// Both paths of the broad phase: the step driver's (the scenario default margin: boxes and pairs kept,
// a tenth of the floes moved per call and re-queried) and a full rebuild (margin 0: every floe's AABB and
// query, as every call was before the margin).
void broadPhase() {
  World w = contactScene(400);
  BroadPhase kept(BroadPhase::optionsFrom(SimulationSettings{})), rebuilt;
  kept.findPairs(w);  // buffers reach their size outside the measured region
  rebuilt.findPairs(w);
  const auto move = [&w](int call) {
    for (std::int64_t i = call; i < w.floes.size(); i += 10) w.floes.position_m(i, 0) += 0.2;
  };
  move(0);
  kept.findPairs(w);
  Measured m("broad_phase");
  for (int s = 1; s <= 3; ++s) {   // as the step driver calls it (a View, no copy)
    move(s);
    kept.findPairs(w);
  }
  rebuilt.findPairs(w);
}

void narrowPhase() {
  World w = contactScene(400);
  // Jostled as in perf/narrow_phase_bench: neighbours overlap, so most pairs make contacts (the broad phase
  // bounds the floes where they are now: before the margin it read the AABBs of set-up, from before the jostle).
  for (std::int64_t i = 0; i < w.floes.size(); ++i) {
    CounterRng rng(3, RandomStream::IceField, 9, static_cast<std::uint64_t>(i));
    w.floes.position_m(i, 0) += rng.uniform(-0.4, 0.4);
    w.floes.position_m(i, 1) += rng.uniform(-0.4, 0.4);
  }
  BroadPhase bp;
  std::vector<BodyPair> pairs;
  bp.findPairs(w, pairs);
  NarrowPhase np;
  ContactCache cache;
  ContactBuffers contacts;
  np.computeContacts(w, pairs, contacts, &cache);
  cache.store(w, contacts);
  Measured m("narrow_phase");
  for (int s = 0; s < 2; ++s) {
    np.computeContacts(w, pairs, contacts, &cache);
    cache.store(w, contacts);
  }
}

// The solver scene of perf/solver_bench: neighbour contacts of the field and a dynamic box vessel.
World solverScene(std::int64_t floes) {
  World w = makeBenchmarkField(floes, 0.75, 5, 20, 1.0, 42);
  const std::size_t v = addBoxVessel(w, 1.0, 1.0);
  w.bodies[v].motion = MotionType::Dynamic;
  w.bodies[v].setMass(w.bodies[v].mass_kg, w.bodies[v].inertia_body_kgm2);
  for (std::int64_t i = 0; i < w.floes.size(); ++i) w.floes.velocity_mps(i, 0) = -0.2;
  return w;
}

void colouring() {
  World w = solverScene(400);
  ContactBuffers contacts;
  solver_detail::makeNeighbourContacts(w, contacts, {});
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  const SolverSettings settings = SolverSettings::fixedIterations(0);
  solver.solveVelocities(w, contacts, joints, settings, 0.01);
  const ColouringInput in = solver.colouringInput();
  GraphColouring g;
  Colouring out;
  g.colour(in, false, out);
  Measured m("colouring");
  g.colour(in, false, out);
  for (int r = 0; r < 2; ++r) g.colour(in, true, out);
}

void solve() {
  World w = solverScene(400);
  ContactBuffers contacts;
  solver_detail::makeNeighbourContacts(w, contacts, {});
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  // The cost of 10 PGS iterations: this stage gates the kernels per iteration. How many iterations error
  // control takes is a property of the scene (this field of overlapping circles is jammed and needs its cap,
  // docs/solver.md); the `step` stage runs at the defaults.
  const SolverSettings settings = SolverSettings::fixedIterations(10);
  solver.solveVelocities(w, contacts, joints, settings, 0.01);
  solver.correctPositions(w, contacts, settings, 0.01);
  Measured m("solve");
  solver.solveVelocities(w, contacts, joints, settings, 0.01);
  solver.correctPositions(w, contacts, settings, 0.01);
}

void fluid() {
  std::vector<FloeSpec> specs;
  for (int i = 0; i < 1000; ++i) {   // perf/fluid_bench's field of random 4-8-gons on a 10 m grid
    CounterRng rng(11, RandomStream::IceField, 0, static_cast<std::uint64_t>(i));
    FloeSpec s;
    const int nv = rng.integer(4, 8);
    const double r = rng.uniform(1, 4);
    const Eigen::Vector2d c(10.0 * (i % 32), 10.0 * (i / 32));
    for (int k = 0; k < nv; ++k) {
      const double t = 2 * M_PI * (k + 0.3 * rng.uniform()) / nv;
      s.outline_world_m.push_back(c + r * Eigen::Vector2d(std::cos(t), std::sin(t)));
    }
    s.thickness_m = rng.uniform(0.3, 1.2);
    s.center_z_m = 0.5 * s.thickness_m - s.thickness_m * 900.0 / 1025.0 + rng.uniform(-0.02, 0.02);
    s.velocity_mps = Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0);
    specs.push_back(s);
  }
  FloeBuffers floes;
  floes.append(specs);
  Environment env;
  env.current_mps = Eigen::Vector3d(0.2, 0.1, 0);
  const std::vector<IceMaterial> materials{IceMaterial{}};
  const HullMeshes ship = makeShipHull(100, 20, 7, 12, 25, 30);
  RigidBody body;
  body.fluid_mesh = std::make_shared<TriangleMesh>(ship.fluid);
  body.fluid_mesh_volume_m3 = ship.fluid_volume_m3;
  body.fluid_mesh_avg_length_m = meshAverageLength(ship.fluid);
  body.mass_kg = 1025 * ship.displacement_m3;
  body.velocity_mps = Eigen::Vector3d(2, 0.1, 0);
  applyFloeGravityAndFluid(floes, env, materials);
  double sink = 0;
  {
    Measured m("fluid");
    for (int r = 0; r < 2; ++r) applyFloeGravityAndFluid(floes, env, materials);
    for (int k = 0; k < 10; ++k) {
      body.position_m.z() = 0.01 * k;
      sink += computeFluidLoad(body, env).force_N.z();
    }
  }
  std::printf("gate_check fluid_sink=%.6e\n", sink);
}

void slicing() {
  const test::WigleyGrid g{100.0, 16.0, 8.0, -6.0, 2.0, 80, 12};
  const HullSlicer slicer(std::make_shared<const TriangleMesh>(test::makeWigleyMesh(g)));
  const Eigen::Vector3d pos(0, 0, 0);
  const Eigen::Quaterniond q = quaternionFromCardan(0.01, -0.005, 0.0);
  const int n = 200;
  std::vector<SlicePlane> planes;
  for (int k = 0; k < n; ++k) {   // perf/slicing_bench's planes along both sides of the waterline
    const double x = -48.0 + 96.0 * (k / 2) / (n / 2);
    const double y = (k % 2 ? 1 : -1) * 0.5 * g.B * (1 - 4 * x * x / (g.L * g.L));
    planes.push_back(SlicePlane::fromFrame(Eigen::Vector3d(x, y, 0.05 * std::sin(0.7 * k)),
                                           quaternionFromCardan(0.02 * std::sin(k), 0.02 * std::cos(k), 0.1 * k)));
  }
  std::vector<HullSection> out(n);
  std::vector<SliceScratch> scratch(n);
  const SliceFootprint fp{Eigen::Vector2d::Zero(), 3.0};
  slicer.slice(pos, q, planes[0], fp, out[0], scratch[0]);
  Measured m("slicing");
  parallelFor("icetank::gate::slicing", static_cast<Index>(n), [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    slicer.slice(pos, q, planes[k], fp, out[k], scratch[k]);
  });
}

void fracture() {
  // perf/fracture_bench's scene, small: 40 floes on 7 columns, one loaded patch each, at rest.
  World w;
  CrushingPatches patches;
  FractureBenchOptions scene;
  scene.floes = 40;
  scene.columns = 7;
  scene.two_patches_every = 0;
  scene.drift = false;
  makeFractureBenchScene(scene, w, patches);
  const FractureSettings settings = fractureSettingsFrom(IceProperties{});
  FractureResult r;
  {
    Measured m("fracture");
    r = computeFractures(w, patches, settings, 0.01, 1, 1);
  }
  std::printf("gate_check fracture_events=%zu children=%zu\n", r.events.size(), r.batch.append.size());
}

void iceField() {
  IceFieldSpec s;   // the dense generator, ~300 floes of 5-25 m at 85 %
  s.kind = IceFieldSpec::Kind::Dense;
  s.d_min_m = 5;
  s.d_max_m = 25;
  s.concentration = 0.85;
  s.x_min_m = 10;
  s.x_max_m = 240;
  s.y_min_m = -115;
  s.y_max_m = 115;
  s.seed = 1;
  TankSpec tank;
  tank.length_m = 260;
  tank.width_m = 240;
  std::size_t floes = 0;
  {
    Measured m("icefield");
    floes = generateIceField(s, IceProperties{}, FluidProperties{}, tank).floes.size();
  }
  std::printf("gate_check icefield_floes=%zu\n", floes);
}

void hdf5() {
  World world;
  std::vector<FloeSpec> specs(300);
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const double cx = 8 + 1.5 * static_cast<double>(k % 18), cy = 1.5 * static_cast<double>(k / 18);
    for (int v = 0; v < 5; ++v)
      specs[k].outline_world_m.emplace_back(cx + 0.6 * std::cos(2 * M_PI * v / 5), cy + 0.6 * std::sin(2 * M_PI * v / 5));
  }
  world.floes.append(specs);
  Scenario sc;
  sc.scene.tank.length_m = 60;
  sc.scene.tank.width_m = 60;
  sc.output.csv_file = "";
  sc.output.snapshot_interval_steps = 0;
  const std::string dir = (std::filesystem::temp_directory_path() / ("icetank_gate_" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(dir);
  {
    ResultWriter writer(sc, dir, 1);
    Measured m("hdf5");
    StepRecord r;
    for (long s = 1; s <= 200; ++s) {
      r.step = s;
      r.time_s = 0.01 * static_cast<double>(s);
      r.contact_force_N = {std::sin(0.01 * s), 0, 1};
      writer.writeStep(r);
    }
    writer.writeSnapshot(captureSnapshot(world));
    writer.close();
  }
  std::filesystem::remove_all(dir);
}

void wholeStep() {
  // perf/scaling/scene_step_bench's scene at 300 floes: the full Simulation (field_100k's settings, its ice
  // field off) with its World replaced by the benchmark field and a box vessel pushing at 1 m/s.
  Scenario sc = loadScenario("field_100k");
  sc.scene.ice_field.kind = IceFieldSpec::Kind::None;
  sc.simulation.time_step_s = 0.01;
  sc.simulation.solver_reference_speed_mps = 1.0;   // the box vessel's speed; error control at its defaults
  SimulationOptions opt;
  opt.write_output = false;
  opt.steps = 4;
  Simulation sim(sc, opt);
  sim.world() = makeBenchmarkField(300, 0.75, 5, 20, 1.0, 1);
  addBoxVessel(sim.world(), 1.0, 10.0);   // bow 10 m into the field: hull contacts from step 1
  sim.step();
  {
    Measured m("step");
    for (int k = 0; k < 3; ++k) sim.step();
  }
  std::printf("gate_check step_floes=%lld hash=0x%016llx\n", static_cast<long long>(sim.world().floes.size()),
              static_cast<unsigned long long>(sim.stateHash()));
}

void jammed() {
  // perf/jammed_bench's scene (issue 20) with the box hull (the ship's pieces do not build under valgrind) at
  // ~600 floes (508 after generation), restarted from the jammed state that benchmark wrote
  // (perf/gate/jammed_600.ck: `jammed_bench --floes 600 --box-hull --checkpoint-out FILE`, 1.0 manifolds per
  // floe, 227 steps of jamming that would take minutes under valgrind). One step outside the measured region;
  // the measured step runs at the default tolerance, so the count is the kernels times the iterations of a
  // contact-dominated solve. A change of the checkpoint format or of this scene needs the file written again.
  const Scenario sc = jammedScenario(600, "", true);
  const std::string path = ICETANK_SOURCE_DIR "/perf/gate/jammed_600.ck";
  SimulationOptions opt;
  opt.restart = std::make_shared<const Checkpoint>(readCheckpointFile(path));
  opt.restart_path = path;
  opt.checkpoint_interval_wall_s = 0;
  opt.write_output = false;
  Simulation sim(sc, opt);
  sim.step();
  int iterations = 0;
  std::int64_t manifolds = 0;
  {
    Measured m("jammed");
    sim.step();
    iterations = sim.lastRecord().solver_iterations;
    manifolds = sim.lastManifolds();
  }
  std::printf("gate_check jammed_floes=%lld manifolds=%lld solver_iterations=%d hash=0x%016llx\n",
              static_cast<long long>(sim.world().floes.size()), static_cast<long long>(manifolds), iterations,
              static_cast<unsigned long long>(sim.stateHash()));
}

struct Stage {
  const char* name;
  std::function<void()> run;
  bool valgrind_ok;   // false: cannot run under valgrind (see below), skipped there
};
// fracture: CGAL's exact kernel (Epeck) brackets its interval arithmetic with FPU rounding-mode changes,
// which valgrind does not emulate; the polygon intersection of bendPolygon then crashes under valgrind.
const Stage kStages[] = {{"broad_phase", broadPhase, true}, {"narrow_phase", narrowPhase, true},
                         {"colouring", colouring, true},    {"solve", solve, true},
                         {"fluid", fluid, true},            {"slicing", slicing, true},
                         {"fracture", fracture, false},     {"icefield", iceField, true},
                         {"hdf5", hdf5, true},              {"step", wholeStep, true},
                         {"jammed", jammed, true}};

}  // namespace

int main(int argc, char** argv) {
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--stage" && i + 1 < argc) only = argv[++i];
    else if (a == "--list") {
      for (const Stage& s : kStages) std::printf("%s\n", s.name);
      return 0;
    } else {
      std::fprintf(stderr, "usage: gate_workloads [--stage NAME] [--list]\n");
      return 2;
    }
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  Runtime runtime(1);   // 1 thread: the counts must not depend on scheduling
  bool found = false;
  for (const Stage& s : kStages)
    if (only.empty() || only == s.name) {
      found = true;
      if (RUNNING_ON_VALGRIND && !s.valgrind_ok) {
        std::printf("gate_skipped=%s reason=cannot_run_under_valgrind\n", s.name);
        continue;
      }
      s.run();
    }
  if (!found) {
    std::fprintf(stderr, "gate_workloads: unknown stage '%s' (see --list)\n", only.c_str());
    return 2;
  }
  return 0;
}
