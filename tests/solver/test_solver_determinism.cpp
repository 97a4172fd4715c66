// Determinism (shared/STYLE.md 5): the coloured Gauss-Seidel solve and the split impulse give the same bits
// at 1 and 2 threads on a many-body field, for both treatments of the vessel.
#include "kernels/runtime.hpp"
#include "solver_test_scene.hpp"

#include <catch2/catch.hpp>

using namespace icetank;
using namespace icetank::test;

namespace {

std::uint64_t runField(int threads, SimulationSettings::VesselConstraints mode,
                       SimulationSettings::Solver method = SimulationSettings::Solver::Pgs) {
  Runtime::instance()->setThreads(threads);
  World w = makeFieldScene(3000, 11);
  ContactBuffers contacts;
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  SolverSettings settings;
  settings.vessel_constraints = mode;
  settings.method = method;
  settings.max_iterations = 60;   // error control on, but this jammed field of overlapping circles needs its cap
  const double dt = 0.01;
  for (int step = 0; step < 4; ++step) {
    solver_detail::makeNeighbourContacts(w, contacts, {});
    solver.solveVelocities(w, contacts, joints, settings, dt);
    integratePositions(w, dt);
    solver.correctPositions(w, contacts, settings, dt);
  }
  return stateHash(w, contacts);
}

}  // namespace

TEST_CASE("the solve is bit-identical at 1 and 2 threads on a 3000-floe field", "[solver][determinism]") {
  const int before = Runtime::instance()->threads();
  for (auto mode : {SimulationSettings::VesselConstraints::Sequential, SimulationSettings::VesselConstraints::MassSplitting}) {
    const std::uint64_t h1 = runField(1, mode);
    const std::uint64_t h2 = runField(2, mode);
    CHECK(h1 == h2);
    CHECK(h1 != 0);
  }
  Runtime::instance()->setThreads(before);
}

TEST_CASE("the APGD solve is bit-identical at 1 and 2 threads on a 3000-floe field", "[solver][determinism][apgd]") {
  const int before = Runtime::instance()->threads();
  const auto apgd = SimulationSettings::Solver::Apgd;
  const std::uint64_t h1 = runField(1, SimulationSettings::VesselConstraints::Sequential, apgd);
  const std::uint64_t h2 = runField(2, SimulationSettings::VesselConstraints::Sequential, apgd);
  CHECK(h1 == h2);
  CHECK(h1 != runField(1, SimulationSettings::VesselConstraints::Sequential));   // a different solver ran
  Runtime::instance()->setThreads(before);
}
