// Resting contact: warm-started PGS with split impulse holds a stack of three floes on a static surface at
// rest (Metrikin Sec. 5.4, 5.6), with the normal impulses carrying exactly the weight above each contact.
#include "solver_test_scene.hpp"

#include <catch2/catch.hpp>

using namespace icetank;
using namespace icetank::test;

TEST_CASE("a stack of three floes on a static surface stays at rest, drift below 1 mm in 10 s",
          "[solver][stacking]") {
  World w = makeGroundWorld(Eigen::Vector3d(0, 0, -9.81));
  std::vector<std::int64_t> floes;
  for (int k = 0; k < 3; ++k) floes.push_back(addBoxFloe(w, {0, 0, 0.25 + 0.5 * k}, 2.0, 2.0, 0.5));
  std::vector<Eigen::Vector3d> x0;
  for (std::int64_t f : floes) x0.push_back(load3(w.floes.position_m, f));
  ContactBuffers contacts;
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  SolverSettings settings;
  settings.tolerance = 1e-8;   // statics to 1e-3 and a residual of 1e-4 m/s: the converged solve
  const double dt = 0.01;
  SolverStats stats;
  for (int step = 0; step < 1000; ++step) {
    applyGravityAndLoads(w, dt);
    std::vector<ContactSpec> specs;
    addCornerContacts(w, floes[0], rigidHandle(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), specs);
    for (int k = 1; k < 3; ++k) {
      Eigen::Vector3d p, n;
      topPlane(w, floes[static_cast<std::size_t>(k - 1)], p, n);
      addCornerContacts(w, floes[static_cast<std::size_t>(k)], floeHandle(floes[static_cast<std::size_t>(k - 1)]), p, n,
                        specs, ContactPair::IceIce);
    }
    setContacts(contacts, specs);
    stats = solver.solveVelocities(w, contacts, joints, settings, dt);
    integratePositions(w, dt);
    solver.correctPositions(w, contacts, settings, dt);
  }
  double drift = 0;
  for (std::size_t k = 0; k < 3; ++k) drift = std::max(drift, (load3(w.floes.position_m, floes[k]) - x0[k]).norm());
  CHECK(drift < 1e-3);
  // Weight carried: the ground holds all three floes, the middle contact two (oracle: statics, m g dt each).
  const double m = 1.0 / w.floes.inv_mass_perkg(floes[0]);
  double ground = 0, middle = 0;
  for (std::int64_t i = 0; i < 4; ++i) ground += contacts.impulse_normal_Ns(i);
  for (std::int64_t i = 4; i < 8; ++i) middle += contacts.impulse_normal_Ns(i);
  CHECK(ground == Approx(3 * m * 9.81 * dt).epsilon(1e-3));
  CHECK(middle == Approx(2 * m * 9.81 * dt).epsilon(1e-3));
  CHECK(stats.residual_mps < 1e-4);
}

TEST_CASE("with a tolerance the warm-started solve of a settled stack stops before the iteration limit",
          "[solver][stacking]") {
  World w = makeGroundWorld(Eigen::Vector3d(0, 0, -9.81));
  const std::int64_t box = addBoxFloe(w, {0, 0, 0.25}, 2.0, 2.0, 0.5);
  ContactBuffers contacts;
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  SolverSettings settings;
  settings.max_iterations = 50;
  settings.tolerance = 1e-6;   // of the 1 m/s reference speed
  const double dt = 0.01;
  SolverStats first, last;
  for (int step = 0; step < 50; ++step) {
    applyGravityAndLoads(w, dt);
    std::vector<ContactSpec> specs;
    addCornerContacts(w, box, rigidHandle(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), specs);
    setContacts(contacts, specs);
    last = solver.solveVelocities(w, contacts, joints, settings, dt);
    if (step == 0) first = last;
    integratePositions(w, dt);
    solver.correctPositions(w, contacts, settings, dt);
  }
  CHECK(first.iterations > last.iterations);
  CHECK(last.iterations < 50);
  CHECK(last.converged);
  CHECK(last.error_estimate <= 1e-6);
  CHECK(last.residual_mps < 1e-6);
}
