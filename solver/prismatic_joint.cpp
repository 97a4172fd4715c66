#include "solver/prismatic_joint.hpp"

#include "kernels/types/input_error.hpp"
#include "solver/detail/joint_rows.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <string>

namespace icetank {

namespace {

const RigidBody& rigid(const World& world, BodyHandle h, const char* which) {
  if (!isRigid(h) || handleIndex(h) >= world.bodies.size())
    throw InputError("", std::string("prismatic joint ") + which,
                     "must name a rigid body of the world (rigidHandle(index))");
  return world.bodies[handleIndex(h)];
}

// Two unit directions spanning the plane across the free axis.
void lockedDirections(const Eigen::Vector3d& axis, Eigen::Vector3d& d1, Eigen::Vector3d& d2) {
  const Eigen::Vector3d e = std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  d1 = (e - e.dot(axis) * axis).normalized();
  d2 = axis.cross(d1);
}

}  // namespace

PrismaticJoint makePrismaticJoint(const World& world, BodyHandle carriage, BodyHandle vessel,
                                  const Eigen::Vector3d& joint_point_m, const Eigen::Vector3d& axis_world) {
  const RigidBody& a = rigid(world, carriage, "carriage");
  const RigidBody& b = rigid(world, vessel, "vessel");
  if (a.isDynamic() || !b.isDynamic())
    throw InputError("", "prismatic joint", "needs a kinematic or static carriage and a dynamic vessel (got '" +
                                                a.name + "' and '" + b.name + "')");
  if (!(axis_world.norm() > 0)) throw InputError("", "prismatic joint axis", "must be a non-zero vector");
  PrismaticJoint j;
  j.body_a = carriage;
  j.body_b = vessel;
  j.local_anchor_a_m = a.orientation.conjugate() * (joint_point_m - a.position_m);
  j.local_anchor_b_m = b.orientation.conjugate() * (joint_point_m - b.position_m);
  j.local_axis_a = a.orientation.conjugate() * axis_world.normalized();
  j.reference_rotation = (a.orientation.conjugate() * b.orientation).normalized();
  j.joint_point_m = joint_point_m;
  return j;
}

Eigen::Vector3d jointChannelTorque(const PrismaticJoint& joint, const World& world) {
  const RigidBody& b = world.bodies[handleIndex(joint.body_b)];
  return joint.reaction_torque_Nm + (b.position_m - joint.joint_point_m).cross(joint.reaction_force_N);
}

void projectPrismaticJoints(World& world, const std::vector<PrismaticJoint>& joints) {
  for (const PrismaticJoint& j : joints) {
    const RigidBody& a = world.bodies[handleIndex(j.body_a)];
    RigidBody& b = world.bodies[handleIndex(j.body_b)];
    // Rotations: all three locked, so the vessel's orientation is exactly the carriage's times the locked
    // relative rotation.
    b.orientation = (a.orientation * j.reference_rotation).normalized();
    // Translation: move b's joint point onto the slide line through a's joint point.
    const Eigen::Vector3d axis = a.orientation * j.local_axis_a;
    const Eigen::Vector3d pa = a.position_m + a.orientation * j.local_anchor_a_m;
    const Eigen::Vector3d pb = b.position_m + b.orientation * j.local_anchor_b_m;
    const Eigen::Vector3d e = pa - pb;
    b.position_m += e - e.dot(axis) * axis;
  }
}

JointDrift jointDrift(const World& world, const PrismaticJoint& j) {
  const RigidBody& a = world.bodies[handleIndex(j.body_a)];
  const RigidBody& b = world.bodies[handleIndex(j.body_b)];
  const Eigen::Vector3d axis = a.orientation * j.local_axis_a;
  const Eigen::Vector3d e =
      (b.position_m + b.orientation * j.local_anchor_b_m) - (a.position_m + a.orientation * j.local_anchor_a_m);
  JointDrift d;
  d.lateral_m = (e - e.dot(axis) * axis).norm();
  d.angle_rad = (a.orientation * j.reference_rotation).angularDistance(b.orientation);
  return d;
}

namespace solver_detail {

JointRows prepareJointRows(const World& world, const PrismaticJoint& joint, const SolverBodies& bodies,
                           std::int64_t a, std::int64_t b) {
  const RigidBody& ra = world.bodies[handleIndex(joint.body_a)];
  const RigidBody& rb = world.bodies[handleIndex(joint.body_b)];
  JointRows r;
  r.a = a;
  r.b = b;
  const Eigen::Vector3d axis = ra.orientation * joint.local_axis_a;
  lockedDirections(axis, r.d1, r.d2);
  const Eigen::Vector3d pb = rb.position_m + rb.orientation * joint.local_anchor_b_m;
  r.rb_m = pb - rb.position_m;
  // Before the first box update (a bare world in a test) the box is empty: count the angle as 1 m of hull.
  const double half_diagonal_m = 0.5 * (rb.aabb_max_m - rb.aabb_min_m).norm();
  r.reach_m = half_diagonal_m > 0 ? half_diagonal_m : 1.0;
  // a's point that coincides with b's joint point: the rows then state that b's joint point does not move
  // across the axis relative to a.
  const Eigen::Vector3d r_a = pb - ra.position_m;
  r.ja.setZero();
  r.jb.setZero();
  const Eigen::Vector3d d[2] = {r.d1, r.d2};
  for (int k = 0; k < 2; ++k) {
    r.ja.block<1, 3>(k, 0) = -d[k].transpose();
    r.ja.block<1, 3>(k, 3) = -(r_a.cross(d[k])).transpose();
    r.jb.block<1, 3>(k, 0) = d[k].transpose();
    r.jb.block<1, 3>(k, 3) = (r.rb_m.cross(d[k])).transpose();
  }
  for (int k = 0; k < 3; ++k) {
    r.ja(2 + k, 3 + k) = -1;
    r.jb(2 + k, 3 + k) = 1;
  }
  auto invMass = [&](std::int64_t i) {
    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
    if (!bodies.dynamic(i)) return m;
    m.block<3, 3>(0, 0) = bodies.inv_mass_perkg(i) * Eigen::Matrix3d::Identity();
    const auto& s = bodies.inv_inertia_perkgm2;
    m.block<3, 3>(3, 3) << s(i, 0), s(i, 3), s(i, 4), s(i, 3), s(i, 1), s(i, 5), s(i, 4), s(i, 5), s(i, 2);
    return m;
  };
  const Eigen::Matrix<double, 5, 5> k =
      r.ja * invMass(a) * r.ja.transpose() + r.jb * invMass(b) * r.jb.transpose();
  r.k_inv = k.ldlt().solve(Eigen::Matrix<double, 5, 5>::Identity());
  return r;
}

void applyJointImpulse(const JointRows& r, const SolverBodies& bodies, const Vec3Buffer& v, const Vec3Buffer& w,
                       const Vector5& impulse) {
  for (std::int64_t i : {r.a, r.b}) {
    if (!bodies.dynamic(i)) continue;
    const Eigen::Matrix<double, 6, 1> g = (i == r.a ? r.ja : r.jb).transpose() * impulse;   // J^T p
    add3(v, i, bodies.inv_mass_perkg(i) * g.head<3>());
    add3(w, i, symMul(bodies.inv_inertia_perkgm2, i, g.tail<3>()));
  }
}

namespace {
Vector5 jointVelocity(const JointRows& r, const Vec3Buffer& v, const Vec3Buffer& w) {
  Eigen::Matrix<double, 6, 1> ua, ub;
  ua << load3(v, r.a), load3(w, r.a);
  ub << load3(v, r.b), load3(w, r.b);
  return r.ja * ua + r.jb * ub;
}
// |J u| with the angular rows as speeds at the hull's reach [m/s].
double jointSpeedError(const JointRows& r, const Vector5& ju) {
  return std::max(ju.head<2>().cwiseAbs().maxCoeff(), r.reach_m * ju.tail<3>().cwiseAbs().maxCoeff());
}
}  // namespace

double solveJointRows(JointRows& r, const SolverBodies& bodies, const Vec3Buffer& v, const Vec3Buffer& w,
                      Vector5& accumulated) {
  const Vector5 ju = jointVelocity(r, v, w);
  const Vector5 dp = -(r.k_inv * ju);
  accumulated += dp;
  applyJointImpulse(r, bodies, v, w, dp);
  return jointImpulseSize(r, dp);
}

double jointImpulseSize(const JointRows& r, const Vector5& impulse) {
  return std::max(impulse.head<2>().cwiseAbs().maxCoeff(), impulse.tail<3>().cwiseAbs().maxCoeff() / r.reach_m);
}

double jointResidual(const JointRows& r, const Vec3Buffer& v, const Vec3Buffer& w) {
  return jointSpeedError(r, jointVelocity(r, v, w));
}

}  // namespace solver_detail

}  // namespace icetank
