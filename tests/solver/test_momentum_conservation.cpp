// Contact impulses act equal and opposite (Metrikin Sec. 5.4, Newton's third law in J_cont,ji): a free
// floe-floe impact conserves linear and angular momentum, and a central impact follows Newton's restitution law.
#include "solver_test_scene.hpp"

#include <catch2/catch.hpp>

using namespace icetank;
using namespace icetank::test;

namespace {

// Linear momentum and angular momentum about the origin of all dynamic floes.
void momentum(const World& w, Eigen::Vector3d& p, Eigen::Vector3d& l) {
  p.setZero();
  l.setZero();
  const FloeBuffers& f = w.floes;
  for (std::int64_t i = 0; i < f.size(); ++i) {
    const double m = 1.0 / f.inv_mass_perkg(i);
    const Eigen::Matrix3d R = loadQuat(f.orientation, i).toRotationMatrix();
    const Eigen::Matrix3d I = R * load3(f.inv_inertia_body_perkgm2, i).cwiseInverse().asDiagonal() * R.transpose();
    p += m * load3(f.velocity_mps, i);
    l += load3(f.position_m, i).cross(m * load3(f.velocity_mps, i)) + I * load3(f.angular_velocity_radps, i);
  }
}

}  // namespace

TEST_CASE("an off-centre floe-floe impact with friction conserves linear and angular momentum",
          "[solver][momentum]") {
  World w = makeGroundWorld(Eigen::Vector3d::Zero());
  w.contact[0] = ContactProperties{0.6, 0.4, 0.3};
  const std::int64_t a = addBoxFloe(w, {0, 0, 0}, 2.0, 1.0, 0.5, {1.0, 0.3, 0.0});
  const std::int64_t b = addBoxFloe(w, {2.0, 0.4, 0.05}, 2.0, 1.5, 0.7, {-0.5, -0.2, 0.1});
  store3(w.floes.angular_velocity_radps, a, Eigen::Vector3d(0.0, 0.0, 0.4));
  // Two contacts on the touching faces, off the line of centres (a's face x = 1, normal +x towards b).
  std::vector<ContactSpec> specs;
  for (std::uint32_t k = 0; k < 2; ++k) {
    ContactSpec s;
    s.a = floeHandle(a);
    s.b = floeHandle(b);
    s.normal = Eigen::Vector3d(1, 0.1, 0).normalized();
    s.point_a_m = Eigen::Vector3d(1.0, k == 0 ? 0.45 : -0.1, 0.1);
    s.point_b_m = s.point_a_m - 0.01 * s.normal;
    s.depth_m = 0.01;
    s.feature = k;
    specs.push_back(s);
  }
  ContactBuffers contacts;
  setContacts(contacts, specs);
  Eigen::Vector3d p0, l0, p1, l1;
  momentum(w, p0, l0);
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  const SolverStats stats = solver.solveVelocities(w, contacts, joints, SolverSettings::fixedIterations(10), 0.01);
  momentum(w, p1, l1);
  CHECK(contacts.impulse_normal_Ns(0) + contacts.impulse_normal_Ns(1) > 0);   // they did collide
  CHECK((p1 - p0).norm() < 1e-9 * p0.norm());
  CHECK((l1 - l0).norm() < 1e-9 * (l0.norm() + p0.norm()));
  CHECK(stats.iterations == 10);
  // Non-penetration afterwards: the contact points no longer approach.
  for (std::int64_t i = 0; i < 2; ++i) {
    const Eigen::Vector3d ra = load3(contacts.point_a_m, i) - load3(w.floes.position_m, a);
    const Eigen::Vector3d rb = load3(contacts.point_b_m, i) - load3(w.floes.position_m, b);
    const Eigen::Vector3d vr = load3(w.floes.velocity_mps, b) + load3(w.floes.angular_velocity_radps, b).cross(rb) -
                               load3(w.floes.velocity_mps, a) - load3(w.floes.angular_velocity_radps, a).cross(ra);
    CHECK(vr.dot(load3(contacts.normal, i)) > -1e-3);
  }
}

TEST_CASE("a central frictionless impact of equal floes separates at e times the approach speed",
          "[solver][momentum]") {
  for (double e : {0.0, 0.5, 1.0}) {
    World w = makeGroundWorld(Eigen::Vector3d::Zero());
    w.contact[0] = ContactProperties{0.0, 0.0, e};
    const double u = 2.0;
    const std::int64_t a = addBoxFloe(w, {0, 0, 0}, 2.0, 2.0, 0.5, {u, 0, 0});
    const std::int64_t b = addBoxFloe(w, {2.0, 0, 0}, 2.0, 2.0, 0.5, {-u, 0, 0});
    ContactSpec s;
    s.a = floeHandle(a);
    s.b = floeHandle(b);
    s.normal = Eigen::Vector3d::UnitX();
    s.point_a_m = s.point_b_m = Eigen::Vector3d(1.0, 0, 0);
    ContactBuffers contacts;
    setContacts(contacts, {s});
    ContactSolver solver;
    std::vector<PrismaticJoint> joints;
    solver.solveVelocities(w, contacts, joints, SolverSettings{}, 0.01);
    INFO("e = " << e);
    CHECK(w.floes.velocity_mps(a, 0) == Approx(-e * u).margin(1e-12));
    CHECK(w.floes.velocity_mps(b, 0) == Approx(e * u).margin(1e-12));
    const double m = 1.0 / w.floes.inv_mass_perkg(a);
    CHECK(contacts.impulse_normal_Ns(0) == Approx(m * u * (1 + e)).epsilon(1e-12));
  }
}
