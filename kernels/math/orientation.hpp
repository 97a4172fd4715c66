#pragma once
// Orientation conventions of Metrikin (2014), pinned by tests/kernels/test_orientation.cpp.
//
// Quaternions rotate body -> world (v_world = q * v_body * q^-1) and are stored (x, y, z, w). Cardan angles
// (roll r about x, pitch p about y, yaw y about z) compose as R = Rz(yaw) Ry(pitch) Rx(roll) (Sec. 4.1 and
// the yaw-pitch-roll output of Sec. 6.1 are this convention). The paper writes its rotation matrix R the
// other way round (v_local = R v_global, Sec. 5.3), which is why the differences in its printed Alg. 1 carry
// the opposite sign: applied to our body -> world matrix, Alg. 1 is the branch structure below.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace icetank {

// Alg. 1: rotation matrix (body -> world) to unit quaternion, branching on the trace and the largest diagonal
// element so that the divisor S never becomes small.
Eigen::Quaterniond quaternionFromMatrix(const Eigen::Matrix3d& R);

// Sec. 4.1: Cardan angles [rad] to a unit quaternion.
Eigen::Quaterniond quaternionFromCardan(double roll_rad, double pitch_rad, double yaw_rad);

// Sec. 4.1: "Q_init = Q_user Q_principal = Q2 Q1" with the components as printed in the paper. Written out,
// they are the Hamilton product Q1 ⊗ Q2: the paper's quaternions act on the transposed (global -> local)
// matrices, where the order of composition reverses. With our body -> world quaternions the same physical
// composition ("apply the user rotation to the principal axes") is Q_user ⊗ Q_principal, which is what the
// vessel set-up uses; this function keeps the paper's formula so the test can pin the relation.
Eigen::Quaterniond composeQuaternions(const Eigen::Quaterniond& q2, const Eigen::Quaterniond& q1);

// Sec. 6.1: yaw, pitch, roll [rad] of a unit quaternion (returned as roll, pitch, yaw).
Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond& q);

// Sec. 6.1 (Ardakani & Bridges 2010): roll, pitch, yaw rates [rad/s] from the world angular velocity.
// At gimbal lock (cos pitch = 0) the rates are undefined and zeros are returned, as the paper does.
Eigen::Vector3d rollPitchYawRates(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega_world_radps);

}  // namespace icetank
