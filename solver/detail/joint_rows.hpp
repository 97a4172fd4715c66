#pragma once
// Velocity rows of a prismatic joint for the Gauss-Seidel sweep: the 5x6 Jacobians of both bodies
// (Metrikin Sec. 5.4: J_joint,ik and J_joint,jk) and the inverse of the 5x5 block J M^-1 J^T.
#include "solver/detail/solver_bodies.hpp"
#include "solver/prismatic_joint.hpp"

#include <Eigen/Core>

namespace icetank::solver_detail {

using Matrix56 = Eigen::Matrix<double, 5, 6>;
using Vector5 = Eigen::Matrix<double, 5, 1>;

struct JointRows {
  std::int64_t a = 0, b = 0;         // solver body indices (b may be a mass-splitting copy)
  Matrix56 ja, jb;                   // rows acting on (v, w) of a and of b
  Eigen::Matrix<double, 5, 5> k_inv; // (J M^-1 J^T)^-1
  Eigen::Vector3d rb_m = Eigen::Vector3d::Zero();   // joint point - b's centre of mass
  Eigen::Vector3d d1 = Eigen::Vector3d::UnitX(), d2 = Eigen::Vector3d::UnitY();   // locked directions
  double reach_m = 1;                // b's half bounding-box diagonal: angular rows as speeds/forces at the hull's end
};

// Builds the rows of `joint` at the current pose (solver indices a, b given by the caller).
JointRows prepareJointRows(const World& world, const PrismaticJoint& joint, const SolverBodies& bodies,
                           std::int64_t a, std::int64_t b);
// Applies `impulse` to the bodies' velocities v, w.
void applyJointImpulse(const JointRows& rows, const SolverBodies& bodies, const Vec3Buffer& v,
                       const Vec3Buffer& w, const Vector5& impulse);
// One block solve of J u = 0 on velocities v, w; returns the impulse change it made [N s] (jointImpulseSize).
double solveJointRows(JointRows& rows, const SolverBodies& bodies, const Vec3Buffer& v, const Vec3Buffer& w,
                      Vector5& accumulated);
// Size of a joint impulse in N s: the largest linear row, or angular row / reach_m (the force pair at the
// hull's far end that makes that moment), so that the joint's rows count like contact impulses.
double jointImpulseSize(const JointRows& rows, const Vector5& impulse);
// |J u|_max at the current velocities [m/s], angular rows times reach_m.
double jointResidual(const JointRows& rows, const Vec3Buffer& v, const Vec3Buffer& w);

}  // namespace icetank::solver_detail
