// The carriage's prismatic joint (Metrikin Sec. 4.2, 5.4, 6.1): five locked DOF, heave free. Towed in open
// water with an external load, the vessel keeps its locked DOF within 1e-6 m and rad over 10 s, the joint
// reaction balances the locked part of the load exactly, and heave follows F_z / m.
#include "kernels/types/input_error.hpp"
#include "solver_test_scene.hpp"

#include <catch2/catch.hpp>

using namespace icetank;
using namespace icetank::test;

namespace {

struct TowScene {
  World world;
  std::vector<PrismaticJoint> joints;
};

TowScene makeTowScene(double tow_speed_mps) {
  TowScene s;
  World& w = s.world;
  w.env.gravity_mps2.setZero();   // open water, weight and buoyancy balanced: only the test's load acts
  RigidBody carriage;
  carriage.name = "carriage";
  carriage.role = BodyRole::Carriage;
  carriage.motion = MotionType::Kinematic;
  carriage.position_m = {0, 0, 3};
  carriage.velocity_mps = {tow_speed_mps, 0, 0};
  carriage.setMass(0, Eigen::Vector3d::Zero());
  RigidBody vessel;
  vessel.name = "vessel";
  vessel.role = BodyRole::Vessel;
  vessel.motion = MotionType::Dynamic;
  vessel.position_m = {0.5, 0.2, -0.5};
  vessel.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
  vessel.velocity_mps = {tow_speed_mps, 0, 0};
  vessel.setMass(2e5, {4e6, 2e7, 2.2e7});
  w.bodies = {carriage, vessel};
  w.carriage = 0;
  w.vessel = 1;
  s.joints.push_back(makePrismaticJoint(w, rigidHandle(0), rigidHandle(1), {0.5, 0.2, 1.0}));
  return s;
}

}  // namespace

TEST_CASE("a towed vessel keeps its five locked DOF within 1e-6 over 10 s and heaves freely",
          "[solver][joint]") {
  TowScene s = makeTowScene(1.5);
  World& w = s.world;
  RigidBody& vessel = w.bodies[1];
  const Eigen::Vector3d force(-3e4, 8e3, 2e3), torque(5e3, -1e4, 2e4);
  ContactBuffers contacts;   // open water: no contacts
  ContactSolver solver;
  const SolverSettings settings;
  const double dt = 0.01;
  const double z0 = vessel.position_m.z();
  double worst_lateral = 0, worst_angle = 0;
  for (int step = 0; step < 1000; ++step) {
    vessel.force_N = force;
    vessel.torque_Nm = torque;
    applyGravityAndLoads(w, dt);
    solver.solveVelocities(w, contacts, s.joints, settings, dt);
    integratePositions(w, dt);
    solver.correctPositions(w, contacts, s.joints, settings, dt);
    const JointDrift d = jointDrift(w, s.joints[0]);
    worst_lateral = std::max(worst_lateral, d.lateral_m);
    worst_angle = std::max(worst_angle, d.angle_rad);
  }
  CHECK(worst_lateral < 1e-6);
  CHECK(worst_angle < 1e-6);
  // The vessel went with the carriage.
  CHECK(vessel.position_m.x() - w.bodies[0].position_m.x() == Approx(0.5).margin(1e-6));
  CHECK(vessel.velocity_mps.x() == Approx(1.5).margin(1e-9));
  // Heave is free: z(t) = z0 + 1/2 (F_z / m) t^2 with the symplectic Euler sum dt^2 n (n + 1) / 2.
  const double n = 1000;
  CHECK(vessel.position_m.z() - z0 == Approx(force.z() / 2e5 * dt * dt * n * (n + 1) / 2).epsilon(1e-9));
  // Reaction on the vessel: balances the locked load exactly, nothing along the free axis.
  const PrismaticJoint& j = s.joints[0];
  CHECK(j.reaction_force_N.x() == Approx(-force.x()).epsilon(1e-9));
  CHECK(j.reaction_force_N.y() == Approx(-force.y()).epsilon(1e-9));
  CHECK(j.reaction_force_N.z() == Approx(0).margin(1e-6));
  CHECK((j.reaction_torque_Nm + torque).norm() < 1e-6 * torque.norm());
  // The Sec. 6.1 channel torque about the joint point adds (r_CoM - r_joint) x f_joint.
  const Eigen::Vector3d channel = jointChannelTorque(j, w);
  CHECK((channel - (j.reaction_torque_Nm + (vessel.position_m - j.joint_point_m).cross(j.reaction_force_N))).norm() <
        1e-9 * torque.norm());
}

TEST_CASE("a prismatic joint between two dynamic bodies or with a floe handle is rejected with InputError",
          "[solver][joint]") {
  TowScene s = makeTowScene(1.0);
  World& w = s.world;
  w.bodies[0].motion = MotionType::Dynamic;
  CHECK_THROWS_AS(makePrismaticJoint(w, rigidHandle(0), rigidHandle(1), Eigen::Vector3d::Zero()), InputError);
  CHECK_THROWS_AS(makePrismaticJoint(w, floeHandle(0), rigidHandle(1), Eigen::Vector3d::Zero()), InputError);
  CHECK_THROWS_AS(makePrismaticJoint(w, rigidHandle(7), rigidHandle(1), Eigen::Vector3d::Zero()), InputError);
}
