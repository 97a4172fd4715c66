// Time integration (Sec. 5.6) and the external loads around it (Sec. 5.3): semi-implicit Euler against its
// discrete closed form, the implicit gyroscopic step against conservation of angular momentum, motion types,
// thrust in the vessel frame, and bitwise equality at 1 and 2 threads.
#include <catch2/catch.hpp>

#include "kernels/dynamics/external_loads.hpp"
#include "kernels/dynamics/integrate.hpp"
#include "kernels/runtime.hpp"

#include <cmath>

using namespace icetank;

namespace {

RigidBody freeBody(const Eigen::Vector3d& inertia) {
  RigidBody b;
  b.motion = MotionType::Dynamic;
  b.setMass(10.0, inertia);
  return b;
}

Eigen::Vector3d angularMomentumWorld(const RigidBody& b) {
  const Eigen::Matrix3d R = b.orientation.toRotationMatrix();
  return R * b.inertia_body_kgm2.cwiseProduct(R.transpose() * b.angular_velocity_radps);
}

}  // namespace

TEST_CASE("a constant force gives the semi-implicit Euler closed form v_n = n dt F/m, x_n = n(n+1)/2 dt^2 F/m",
          "[kernels][integration]") {
  RigidBody b = freeBody({1, 1, 1});
  const Eigen::Vector3d F(3, -2, 1);
  const double dt = 0.01;
  const int n = 500;
  for (int i = 0; i < n; ++i) {
    b.force_N = F;
    integrateBodyVelocity(b, dt);
    integrateBodyPosition(b, dt);
  }
  const Eigen::Vector3d a = F / b.mass_kg;
  CHECK((b.velocity_mps - n * dt * a).norm() == Approx(0).margin(1e-12));
  CHECK((b.position_m - 0.5 * n * (n + 1) * dt * dt * a).norm() == Approx(0).margin(1e-11));
}

TEST_CASE("a constant spin turns the orientation by 2 atan(w dt / 2) per step about a fixed axis",
          "[kernels][integration]") {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 2).normalized();
  const double w = 1.3, dt = 0.02;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int i = 0; i < 100; ++i) q = advanceOrientation(q, w * axis, dt);
  const Eigen::AngleAxisd aa(q);
  CHECK(aa.angle() == Approx(100 * 2 * std::atan(0.5 * w * dt)).epsilon(1e-12));
  CHECK((aa.axis() - axis).norm() == Approx(0).margin(1e-12));
  CHECK(q.norm() == Approx(1).epsilon(1e-15));
}

namespace {
// Largest relative change of |L| (world frame) of a torque-free body over `seconds`, and the final state.
double tumbleDrift(RigidBody& b, double dt, double seconds, bool* gained = nullptr) {
  const double L0 = angularMomentumWorld(b).norm();
  double worst = 0;
  for (int i = 0; i < static_cast<int>(seconds / dt); ++i) {
    integrateBodyVelocity(b, dt);
    integrateBodyPosition(b, dt);
    const double L = angularMomentumWorld(b).norm();
    worst = std::max(worst, std::abs(L - L0) / L0);
    if (gained && L > L0 * (1 + 1e-12)) *gained = true;
  }
  return worst;
}
}  // namespace

TEST_CASE("a tumbling torque-free body never gains angular momentum with the implicit gyroscopic step",
          "[kernels][integration]") {
  // Near the unstable intermediate axis, the hardest case. Implicit Euler gives L2 - L1 = -dt w2 x L2, hence
  // |L2|^2 = L1·L2 <= |L1||L2|: |L| can only decay (slowly, towards a spin about the major axis).
  RigidBody b = freeBody({1, 2, 3});
  b.angular_velocity_radps = Eigen::Vector3d(0.1, 4.0, 0.1);
  bool gained = false;
  tumbleDrift(b, 1.0 / 60.0, 100.0, &gained);
  CHECK_FALSE(gained);
  // The explicit gyroscopic update w += -dt I^-1 (w x I w) of the same body gains |L| without bound.
  const Eigen::Vector3d I(1, 2, 3);
  Eigen::Vector3d w(0.1, 4.0, 0.1);
  const double L0 = I.cwiseProduct(w).norm();
  bool blew_up = false;
  for (int i = 0; i < 6000 && !blew_up; ++i) {
    w -= (1.0 / 60.0) * I.cwiseInverse().cwiseProduct(w.cross(I.cwiseProduct(w)));
    blew_up = I.cwiseProduct(w).norm() > 1.5 * L0;
  }
  CHECK(blew_up);
}

TEST_CASE("a slowly tumbling body keeps |L| to a fraction of a per cent, with first-order drift in dt",
          "[kernels][integration]") {
  const auto drift = [](double dt) {
    RigidBody b = freeBody({1, 2, 3});
    b.angular_velocity_radps = Eigen::Vector3d(0.3, 0.2, 1.0);
    return tumbleDrift(b, dt, 20.0);
  };
  const double coarse = drift(0.01), fine = drift(0.005);
  CHECK(coarse < 5e-3);
  CHECK(coarse / fine == Approx(2.0).epsilon(0.2));
}

TEST_CASE("a torque-free body spinning about its major or minor principal axis keeps spinning about it",
          "[kernels][integration]") {
  // The intermediate axis is unstable in the exact dynamics too (round-off grows like exp(2.9 t) here).
  for (int axis : {0, 2}) {
    RigidBody b = freeBody({1, 2, 3});
    b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
    const Eigen::Vector3d spin_world = b.orientation * (5.0 * Eigen::Vector3d::Unit(axis));
    b.angular_velocity_radps = spin_world;
    for (int i = 0; i < 2000; ++i) {
      integrateBodyVelocity(b, 0.01);
      integrateBodyPosition(b, 0.01);
    }
    CHECK((b.angular_velocity_radps - spin_world).norm() == Approx(0).margin(1e-9));
    const Eigen::Vector3d axis_now = b.orientation * Eigen::Vector3d::Unit(axis);
    CHECK((axis_now - spin_world.normalized()).norm() == Approx(0).margin(1e-9));
  }
}

TEST_CASE("a torque about a principal axis of a body at rest gives w = dt tau / I after one step",
          "[kernels][integration]") {
  const Eigen::Vector3d I(2, 3, 4), tau(0, 0, 8);
  const Eigen::Vector3d w = implicitGyroscopicStep(I, Eigen::Vector3d::Zero(), tau, 0.1);
  CHECK((w - Eigen::Vector3d(0, 0, 0.2)).norm() == Approx(0).margin(1e-15));
}

TEST_CASE("static bodies never move, kinematic ones move with their set velocity, dynamic ones with loads",
          "[kernels][integration]") {
  World world;
  RigidBody wall;   // static
  wall.velocity_mps = Eigen::Vector3d(1, 0, 0);
  RigidBody carriage;
  carriage.motion = MotionType::Kinematic;
  carriage.velocity_mps = Eigen::Vector3d(0.5, 0, 0);
  carriage.setMass(1e6, {1, 1, 1});
  RigidBody ship = freeBody({1, 1, 1});
  world.bodies = {wall, carriage, ship};
  for (RigidBody& b : world.bodies) b.force_N = Eigen::Vector3d(0, 0, 100);
  integrateVelocities(world, 0.1);
  integratePositions(world, 0.1);
  CHECK(world.bodies[0].position_m == Eigen::Vector3d::Zero());
  CHECK(world.bodies[1].velocity_mps == Eigen::Vector3d(0.5, 0, 0));
  CHECK(world.bodies[1].position_m.x() == Approx(0.05).epsilon(1e-15));
  CHECK(world.bodies[2].velocity_mps.z() == Approx(0.1 * 100 / 10).epsilon(1e-15));
}

TEST_CASE("gravity weighs floes and dynamic bodies only, and clearLoads starts the step from zero", "[kernels][loads]") {
  World world;
  FloeSpec s;
  s.outline_world_m = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  s.thickness_m = 0.5;
  s.center_z_m = 10;   // in the air: gravity alone
  world.floes.append({s});
  RigidBody ship = freeBody({1, 1, 1});
  RigidBody carriage;
  carriage.motion = MotionType::Kinematic;
  world.bodies = {ship, carriage};
  world.bodies[1].force_N = Eigen::Vector3d(1, 2, 3);
  clearLoads(world);
  CHECK(world.bodies[1].force_N == Eigen::Vector3d::Zero());
  applyGravityAndFluid(world);
  CHECK(world.floes.force_N(0, 2) == Approx(-9.81 * 900 * 2 * 0.5).epsilon(1e-14));
  CHECK(world.bodies[0].force_N.z() == Approx(-9.81 * 10).epsilon(1e-14));
  CHECK(world.bodies[1].force_N == Eigen::Vector3d::Zero());
}

TEST_CASE("thrust given in the vessel frame acts along the vessel's heading", "[kernels][loads]") {
  RigidBody ship = freeBody({1, 1, 1});
  ship.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));   // heading +y
  applyThrust(ship, Eigen::Vector3d(1000, 0, 0), Eigen::Vector3d(0, 0, 50));
  CHECK((ship.force_N - Eigen::Vector3d(0, 1000, 0)).norm() == Approx(0).margin(1e-10));
  CHECK((ship.torque_Nm - Eigen::Vector3d(0, 0, 50)).norm() == Approx(0).margin(1e-12));
  applyForceAtPoint(ship, Eigen::Vector3d(0, 10, 0), Eigen::Vector3d(2, 0, 0));
  CHECK(ship.torque_Nm.z() == Approx(50 + 2 * 10).epsilon(1e-14));
}

TEST_CASE("a floe slab's equilibrium centre height is h/2 - h rho_i / rho_w", "[kernels][integration]") {
  CHECK(floeEquilibriumCenterZ(1.0, 900, 1025) == Approx(0.5 - 900.0 / 1025.0).epsilon(1e-15));
  CHECK_THROWS_AS(floeEquilibriumCenterZ(1.0, 1100, 1025), std::invalid_argument);
}

TEST_CASE("loads and integration of many floes give the same bits at 1 and 2 threads", "[kernels][integration]") {
  const auto run = [](int threads) {
    Runtime::instance()->setThreads(threads);
    World w;
    std::vector<FloeSpec> specs;
    for (int i = 0; i < 1000; ++i) {
      FloeSpec s;
      const double r = 0.5 + 0.001 * i;
      for (int k = 0; k < 5 + i % 4; ++k)
        s.outline_world_m.emplace_back(3.0 * i + r * std::cos(2 * M_PI * k / (5 + i % 4)), r * std::sin(2 * M_PI * k / (5 + i % 4)));
      s.thickness_m = 0.3 + 0.0005 * i;
      s.center_z_m = 0.1 * std::sin(i);
      s.angular_velocity_radps = Eigen::Vector3d(0.05 * std::cos(i), 0.05 * std::sin(3 * i), 0.3);
      specs.push_back(s);
    }
    w.floes.append(specs);
    w.env.current_mps = Eigen::Vector3d(0.3, 0.1, 0);
    for (int n = 0; n < 50; ++n) {
      clearLoads(w);
      applyGravityAndFluid(w);
      integrateVelocities(w, 0.02);
      integratePositions(w, 0.02);
    }
    std::vector<double> state;
    for (std::int64_t i = 0; i < w.floes.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        state.push_back(w.floes.position_m(i, c));
        state.push_back(w.floes.angular_velocity_radps(i, c));
      }
    return state;
  };
  const int before = Runtime::instance()->threads();
  const auto one = run(1);
  const auto two = run(2);
  Runtime::instance()->setThreads(before);
  CHECK(one == two);
}
