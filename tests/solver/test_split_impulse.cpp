// Split-impulse position correction (Metrikin Sec. 5.6): penetrations are pushed out with pseudo velocities
// that move positions only, so resolving even a deep overlap adds no kinetic energy; beta follows
// min(beta0, 1 - p_n / p_lim), and contacts with position_correction == 0 are left alone.
#include "solver/energy.hpp"
#include "solver/split_impulse.hpp"
#include "solver_test_scene.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace icetank;
using namespace icetank::test;

TEST_CASE("beta is min(beta0, 1 - p_n / p_lim) and zero at the crushing limit", "[solver][split_impulse]") {
  CHECK(splitImpulseBeta(0.8, 5.0, kUnlimitedImpulse) == 0.8);
  CHECK(splitImpulseBeta(0.8, 5.0, 10.0) == Approx(0.5));
  CHECK(splitImpulseBeta(0.8, 1.0, 10.0) == Approx(0.8));
  CHECK(splitImpulseBeta(0.8, 10.0, 10.0) == 0.0);
  CHECK(splitImpulseBeta(0.8, 0.0, 0.0) == 0.0);
}

TEST_CASE("a deep initial overlap is resolved by split impulse without adding kinetic energy",
          "[solver][split_impulse]") {
  World w = makeGroundWorld(Eigen::Vector3d::Zero());
  const double depth0 = 0.2;
  const std::int64_t lower = addBoxFloe(w, {0, 0, 0.25 - depth0}, 2.0, 2.0, 0.5);   // sunk into the ground
  const std::int64_t upper = addBoxFloe(w, {0.3, 0, 0.75 - 2 * depth0}, 2.0, 2.0, 0.5);   // and into `lower`
  ContactBuffers contacts;
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  const SolverSettings settings;
  const double dt = 0.01;
  double depth_ground = 0, depth_floes = 0;
  for (int step = 0; step < 30; ++step) {
    std::vector<ContactSpec> specs;
    addCornerContacts(w, lower, rigidHandle(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), specs);
    Eigen::Vector3d p, n;
    topPlane(w, lower, p, n);
    addCornerContacts(w, upper, floeHandle(lower), p, n, specs, ContactPair::IceIce);
    setContacts(contacts, specs);
    depth_ground = depth_floes = 0;
    for (std::int64_t i = 0; i < contacts.size(); ++i)
      (i < 4 ? depth_ground : depth_floes) = std::max(i < 4 ? depth_ground : depth_floes, contacts.depth_m(i));
    if (step == 0) {
      CHECK(depth_ground == Approx(depth0));
      CHECK(depth_floes == Approx(depth0));
    }
    solver.solveVelocities(w, contacts, joints, settings, dt);
    integratePositions(w, dt);
    solver.correctPositions(w, contacts, settings, dt);
    // The real velocities stay exactly zero: the pseudo impulses never reach them.
    REQUIRE(kineticEnergy(w) == 0.0);
  }
  // Each step removes about beta0 = 80 % of what is left.
  CHECK(depth_ground < 1e-6);
  CHECK(depth_floes < 1e-6);
}

TEST_CASE("split impulse leaves real velocities bit-identical and skips contacts without position correction",
          "[solver][split_impulse]") {
  World w = makeGroundWorld(Eigen::Vector3d(0, 0, -9.81));
  const std::int64_t sliding = addBoxFloe(w, {0, 0, 0.15}, 2.0, 2.0, 0.5, {1.0, 0.5, 0});   // 0.1 m deep
  const std::int64_t held = addBoxFloe(w, {5, 0, 0.15}, 2.0, 2.0, 0.5);                     // 0.1 m deep
  ContactBuffers contacts;
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  const SolverSettings settings;
  const double dt = 0.01;
  applyGravityAndLoads(w, dt);
  std::vector<ContactSpec> specs;
  addCornerContacts(w, sliding, rigidHandle(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), specs);
  addCornerContacts(w, held, rigidHandle(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), specs);
  for (std::size_t k = 4; k < 8; ++k) specs[k].position_correction = 0;   // like a breakable floe on the hull
  setContacts(contacts, specs);
  solver.solveVelocities(w, contacts, joints, settings, dt);
  integratePositions(w, dt);
  const double ke = kineticEnergy(w);
  const Eigen::Vector3d v = load3(w.floes.velocity_mps, sliding), om = load3(w.floes.angular_velocity_radps, sliding);
  const double z_sliding = w.floes.position_m(sliding, 2), z_held = w.floes.position_m(held, 2);
  solver.correctPositions(w, contacts, settings, dt);
  CHECK(kineticEnergy(w) == ke);
  CHECK(load3(w.floes.velocity_mps, sliding) == v);
  CHECK(load3(w.floes.angular_velocity_radps, sliding) == om);
  // The corrected floe rose by about beta0 * depth; the other did not move.
  CHECK(w.floes.position_m(sliding, 2) - z_sliding == Approx(0.8 * 0.1).epsilon(0.02));
  CHECK(w.floes.position_m(held, 2) == z_held);
}
