// Contact solver benchmark (issue 4): the graph-coloured PGS (10 iterations, warm-started) plus the split
// impulse on a broken-ice field with a dynamic box vessel, at 1 and 2 threads, and the convergence of the two
// vessel treatments (residual after N iterations, docs/solver.md).
//
//   solver_bench [floes=50000] [steps=5]
// Contacts come from overlapping bounding circles (solver/detail/neighbour_contacts.hpp): the constraint
// graph of a real field without the cost of the narrow phase.
#include "kernels/runtime.hpp"
#include "scenarios/bench/bench_scenes.hpp"
#include "solver/contact_solver.hpp"
#include "solver/detail/neighbour_contacts.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace icetank;

namespace {

World makeScene(std::int64_t floes, double concentration, double d_min, double d_max, double overlap_m) {
  World w = makeBenchmarkField(floes, concentration, d_min, d_max, 1.0, 42);
  const std::size_t v = addBoxVessel(w, 1.0, overlap_m);
  RigidBody& vessel = w.bodies[v];
  vessel.motion = MotionType::Dynamic;
  vessel.setMass(vessel.mass_kg, vessel.inertia_body_kgm2);
  for (std::int64_t i = 0; i < w.floes.size(); ++i) w.floes.velocity_mps(i, 0) = -0.2;
  return w;
}

std::uint64_t hashImpulses(const ContactBuffers& c) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::int64_t i = 0; i < c.size(); ++i) {
    std::uint64_t u;
    const double d = c.impulse_normal_Ns(i) + c.impulse_tangent1_Ns(i);
    std::memcpy(&u, &d, sizeof u);
    h = (h ^ u) * 1099511628211ull;
  }
  return h;
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Timing {
  double solve_ms = 0, correct_ms = 0;
  std::uint64_t hash = 0;
  SolverStats stats;
};

// `steps` solves of the same contacts (warm-started from the previous one), as a settled field would see.
Timing timeSolve(std::int64_t floes, int threads, int steps) {
  Runtime::instance()->setThreads(threads);
  World w = makeScene(floes, 0.75, 5, 20, 1.0);   // built afresh: a World copy shares its Views
  ContactBuffers contacts;
  solver_detail::makeNeighbourContacts(w, contacts, {});
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  const SolverSettings settings;
  Timing t;
  solver.solveVelocities(w, contacts, joints, settings, 0.01);   // warm-up: allocations, first colouring
  solver.correctPositions(w, contacts, settings, 0.01);
  for (int s = 0; s < steps; ++s) {
    const double t0 = now_s();
    t.stats = solver.solveVelocities(w, contacts, joints, settings, 0.01);
    const double t1 = now_s();
    solver.correctPositions(w, contacts, settings, 0.01);
    const double t2 = now_s();
    t.solve_ms += 1e3 * (t1 - t0) / steps;
    t.correct_ms += 1e3 * (t2 - t1) / steps;
  }
  t.hash = hashImpulses(contacts);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const std::int64_t floes = argc > 1 ? std::atoll(argv[1]) : 50000;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 5;
  Runtime runtime(1);

  double ms1 = 0;
  for (int threads : {1, 2}) {
    const Timing t = timeSolve(floes, threads, steps);
    if (threads == 1) ms1 = t.solve_ms + t.correct_ms;
    const double ms = t.solve_ms + t.correct_ms;
    std::printf("stage=solver floes=%lld contacts_manifolds=%lld threads=%d iterations=%d colours=%d "
                "sequential_rows=%lld ms_per_step=%.3f solve_ms=%.3f split_impulse_ms=%.3f floes_steps_per_s=%.3e "
                "residual_mps=%.3e parallel_efficiency=%.3f hash=0x%016llx\n",
                static_cast<long long>(floes), static_cast<long long>(t.stats.manifolds), threads, t.stats.iterations,
                t.stats.colours, static_cast<long long>(t.stats.sequential_rows), ms, t.solve_ms, t.correct_ms,
                static_cast<double>(floes) / (1e-3 * ms), t.stats.residual_mps, ms1 / (threads * ms),
                static_cast<unsigned long long>(t.hash));
  }

  // Vessel treatments: small floes at 50 % so that the vessel touches many without jamming the whole field;
  // cold start, residual over the vessel's contacts after N iterations.
  Runtime::instance()->setThreads(2);
  for (auto mode : {SimulationSettings::VesselConstraints::Sequential, SimulationSettings::VesselConstraints::MassSplitting}) {
    for (int n : {5, 10, 20, 50, 200}) {
      World w = makeScene(std::min<std::int64_t>(floes, 20000), 0.5, 1, 3, 40.0);
      ContactBuffers contacts;
      solver_detail::makeNeighbourContacts(w, contacts, {});
      ContactSolver solver;
      std::vector<PrismaticJoint> joints;
      SolverSettings settings = SolverSettings::fixedIterations(n);
      settings.vessel_constraints = mode;
      const SolverStats s = solver.solveVelocities(w, contacts, joints, settings, 0.01);
      Eigen::Vector3d f, tq;
      vesselContactLoad(w, contacts, 0.01, f, tq);
      std::printf("stage=vessel_constraints mode=%s iterations=%d vessel_manifolds=%lld vessel_residual_mps=%.4e "
                  "residual_mps=%.4e vessel_force_x_N=%.6e\n",
                  mode == SimulationSettings::VesselConstraints::Sequential ? "sequential" : "mass_splitting", n,
                  static_cast<long long>(mode == SimulationSettings::VesselConstraints::Sequential ? s.sequential_manifolds
                                                                                                  : s.vessel_copies),
                  s.vessel_residual_mps, s.residual_mps, f.x());
    }
  }
  return 0;
}
