// Graph colouring benchmark (issue 4): greedy colouring of a 50 000-floe field's manifolds, fresh and
// persistent (the previous step's colours tried first). Serial by design (solver/graph_colouring.hpp).
//
//   colouring_bench [floes=50000] [repeats=10]
#include "kernels/runtime.hpp"
#include "scenarios/bench/bench_scenes.hpp"
#include "solver/contact_solver.hpp"
#include "solver/detail/neighbour_contacts.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace icetank;

int main(int argc, char** argv) {
  const std::int64_t floes = argc > 1 ? std::atoll(argv[1]) : 50000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 10;
  Runtime runtime(1);
  World w = makeBenchmarkField(floes, 0.75, 5, 20, 1.0, 42);
  const std::size_t v = addBoxVessel(w, 1.0, 1.0);
  w.bodies[v].motion = MotionType::Dynamic;
  w.bodies[v].setMass(w.bodies[v].mass_kg, w.bodies[v].inertia_body_kgm2);
  ContactBuffers contacts;
  solver_detail::makeNeighbourContacts(w, contacts, {});
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  const SolverSettings settings = SolverSettings::fixedIterations(0);
  solver.solveVelocities(w, contacts, joints, settings, 0.01);   // builds the colouring input
  const ColouringInput in = solver.colouringInput();
  for (bool persistent : {false, true}) {
    GraphColouring g;
    Colouring out;
    g.colour(in, persistent, out);   // the first call fills the persistent table
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < repeats; ++r) g.colour(in, persistent, out);
    const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
    std::int64_t largest = 0;
    for (int c = 0; c < out.colours; ++c) largest = std::max(largest, out.colourSize(c));
    std::printf("stage=colouring floes=%lld manifolds=%lld persistent=%d threads=1 ms_per_step=%.3f colours=%d "
                "largest_colour=%lld sequential=%lld reused=%lld valid=%d\n",
                static_cast<long long>(floes), static_cast<long long>(in.manifolds()), persistent ? 1 : 0, ms,
                out.colours, static_cast<long long>(largest), static_cast<long long>(out.sequential.size()),
                static_cast<long long>(out.reused), colouringIsValid(in, out) ? 1 : 0);
  }
  return 0;
}
