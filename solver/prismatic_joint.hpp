#pragma once
// The prismatic joint between the towing carriage and the vessel (Metrikin Sec. 4.2, 5.4; Erleben 2005
// Sec. 4.9.3): five locked degrees of freedom (relative translation across the axis and all three relative
// rotations), relative translation along the axis (world z for towing) free.
//
// Velocity level: five bilateral rows, solved as one 5x5 block in the sequential part of the contact solve
// (one block solve satisfies the joint exactly against the current contact impulses; the Gauss-Seidel loop
// couples it with the vessel's contacts). Position level: after the position update the locked DOF are
// projected directly (the vessel's orientation is set to carriage * locked relative rotation, and its joint
// point is moved onto the carriage's slide line). Projection moves only the dynamic side; it adds no velocity
// and so no energy, and it keeps the drift at round-off (tests/solver/test_prismatic_joint.cpp).
#include "kernels/world/world.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace icetank {

struct PrismaticJoint {
  BodyHandle body_a = 0;   // the carriage: a rigid handle of a kinematic (or static) body
  BodyHandle body_b = 0;   // the vessel: a rigid handle of a dynamic body
  Eigen::Vector3d local_anchor_a_m = Eigen::Vector3d::Zero();   // joint point in a's body frame
  Eigen::Vector3d local_anchor_b_m = Eigen::Vector3d::Zero();   // joint point in b's body frame
  Eigen::Vector3d local_axis_a = Eigen::Vector3d::UnitZ();       // free direction in a's frame, unit
  Eigen::Quaterniond reference_rotation = Eigen::Quaterniond::Identity();   // locked q_a^-1 q_b
  // Accumulated impulses of the last solve: 2 linear rows [N s] across the axis, 3 angular rows [N m s]
  // about world x, y, z. Warm start in, result out.
  Eigen::Matrix<double, 5, 1> impulse = Eigen::Matrix<double, 5, 1>::Zero();
  // Results of the last solve (Sec. 6.1 carriage-joint channel): load ON the vessel (body b), world frame.
  Eigen::Vector3d reaction_force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d reaction_torque_Nm = Eigen::Vector3d::Zero();   // about b's centre of mass (tau_joint)
  Eigen::Vector3d joint_point_m = Eigen::Vector3d::Zero();        // b's joint point, world, at the solve
};

// A joint at `joint_point_m` (world) locking the current relative pose, free along `axis_world` (unit).
// Throws InputError unless exactly one of the two rigid bodies is dynamic and the other kinematic or static.
PrismaticJoint makePrismaticJoint(const World& world, BodyHandle carriage, BodyHandle vessel,
                                  const Eigen::Vector3d& joint_point_m,
                                  const Eigen::Vector3d& axis_world = Eigen::Vector3d::UnitZ());

// Sec. 6.1: the carriage joint torque channel, tau_joint + (r_CoM - r_joint) x f_joint [N m].
Eigen::Vector3d jointChannelTorque(const PrismaticJoint& joint, const World& world);

// Position-level projection of the locked DOF (run after the position update and the split impulse).
void projectPrismaticJoints(World& world, const std::vector<PrismaticJoint>& joints);

// Locked-DOF error of a joint: offset of b's joint point from a's slide line [m] and relative rotation
// angle from the locked one [rad].
struct JointDrift {
  double lateral_m = 0;
  double angle_rad = 0;
};
JointDrift jointDrift(const World& world, const PrismaticJoint& joint);

}  // namespace icetank
