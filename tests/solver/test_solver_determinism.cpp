// Determinism (shared/STYLE.md 5): the coloured Gauss-Seidel solve and the split impulse give the same bits
// at 1 and 2 threads on a many-body field, for both treatments of the vessel.
#include "kernels/runtime.hpp"
#include "solver_test_scene.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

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

TEST_CASE("the NNCG solve is bit-identical at 1 and 2 threads on a 3000-floe field", "[solver][determinism][nncg]") {
  const int before = Runtime::instance()->threads();
  const auto nncg = SimulationSettings::Solver::Nncg;
  for (auto mode :
       {SimulationSettings::VesselConstraints::Sequential, SimulationSettings::VesselConstraints::MassSplitting}) {
    const std::uint64_t h1 = runField(1, mode, nncg);
    const std::uint64_t h2 = runField(2, mode, nncg);
    CHECK(h1 == h2);
    CHECK(h1 != runField(1, mode));  // a different solver ran
  }
  Runtime::instance()->setThreads(before);
}

TEST_CASE("an NNCG solve ends on projected impulses, also when it stops at its cap", "[solver][nncg]") {
  // The conjugate step extrapolates without projecting (solver/detail/nncg_step.hpp); the solve must still
  // return impulses inside the cone and the crushing limit: it ends on a PGS sweep.
  for (int cap : {3, 7, 60}) {
    World w = makeFieldScene(3000, 11);
    ContactBuffers contacts;
    ContactSolver solver;
    std::vector<PrismaticJoint> joints;
    SolverSettings settings;
    settings.method = SimulationSettings::Solver::Nncg;
    settings.max_iterations = cap;
    double mu_max = 0;
    for (const ContactProperties& c : w.contact) mu_max = std::max({mu_max, c.static_friction, c.kinetic_friction});
    solver_detail::makeNeighbourContacts(w, contacts, {});
    REQUIRE(contacts.size() > 1000);
    solver.solveVelocities(w, contacts, joints, settings, 0.01);
    std::int64_t outside = 0;
    for (std::int64_t i = 0; i < contacts.size(); ++i) {
      const double pn = contacts.impulse_normal_Ns(i);
      const double pt = std::hypot(contacts.impulse_tangent1_Ns(i), contacts.impulse_tangent2_Ns(i));
      outside += !(pn >= 0) || pn > contacts.impulse_limit_Ns(i) || pt > mu_max * pn * (1 + 1e-12) + 1e-300;
    }
    INFO("cap " << cap << ": " << outside << " of " << contacts.size() << " contacts outside the cone or limit");
    CHECK(outside == 0);
  }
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
