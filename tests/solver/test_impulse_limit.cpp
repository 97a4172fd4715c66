// The per-contact upper limit of the normal impulse (Metrikin Sec. 5.2.2, 5.4: 0 <= p_n <= p_lim): no normal
// impulse exceeds it, the stats count the contacts that reach it, and a limited contact transmits exactly it.
#include "solver_test_scene.hpp"

#include <catch2/catch.hpp>

using namespace icetank;
using namespace icetank::test;

TEST_CASE("no normal impulse exceeds its limit and a limited impact transmits exactly the limit",
          "[solver][limit]") {
  World w = makeGroundWorld(Eigen::Vector3d::Zero());
  const double v0 = -2.0;
  const std::int64_t box = addBoxFloe(w, {0, 0, 0.25}, 2.0, 2.0, 0.5, {0, 0, v0});
  const double m = 1.0 / w.floes.inv_mass_perkg(box);
  const double limit = 0.1 * m * -v0 / 4;   // a tenth of what stopping the box would need, per corner
  std::vector<ContactSpec> specs;
  addCornerContacts(w, box, rigidHandle(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), specs);
  for (ContactSpec& s : specs) s.limit_Ns = limit;
  ContactBuffers contacts;
  setContacts(contacts, specs);
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  const SolverStats stats = solver.solveVelocities(w, contacts, joints, SolverSettings{}, 0.01);
  for (std::int64_t i = 0; i < contacts.size(); ++i) CHECK(contacts.impulse_normal_Ns(i) <= limit);
  CHECK(stats.limited_contacts == 4);
  // Symmetric corners all at the limit: the box slows by exactly 4 p_lim / m.
  CHECK(w.floes.velocity_mps(box, 2) == Approx(v0 + 4 * limit / m).epsilon(1e-12));
}

TEST_CASE("contacts below their limit are not counted as limited", "[solver][limit]") {
  World w = makeGroundWorld(Eigen::Vector3d::Zero());
  const std::int64_t box = addBoxFloe(w, {0, 0, 0.25}, 2.0, 2.0, 0.5, {0, 0, -0.5});
  const double m = 1.0 / w.floes.inv_mass_perkg(box);
  std::vector<ContactSpec> specs;
  addCornerContacts(w, box, rigidHandle(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), specs);
  for (ContactSpec& s : specs) s.limit_Ns = 10 * m;
  ContactBuffers contacts;
  setContacts(contacts, specs);
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  SolverSettings converged;
  converged.tolerance = 1e-8;   // the oracle below is the converged solve, not the default tolerance's
  const SolverStats stats = solver.solveVelocities(w, contacts, joints, converged, 0.01);
  CHECK(stats.limited_contacts == 0);
  CHECK(w.floes.velocity_mps(box, 2) == Approx(0).margin(1e-4));   // 4 coupled rows
  double sum = 0;
  for (std::int64_t i = 0; i < contacts.size(); ++i) sum += contacts.impulse_normal_Ns(i);
  CHECK(sum == Approx(0.5 * m).epsilon(1e-4));
}
