#include "kernels/world/rigid_body.hpp"

namespace icetank {

void RigidBody::setMass(double mass, const Eigen::Vector3d& principal_inertia) {
  mass_kg = mass;
  inertia_body_kgm2 = principal_inertia;
  if (motion == MotionType::Dynamic && mass > 0) {
    inv_mass_perkg = 1.0 / mass;
    inv_inertia_body_perkgm2 = principal_inertia.cwiseInverse();
  } else {
    inv_mass_perkg = 0;
    inv_inertia_body_perkgm2.setZero();
  }
}

Eigen::Matrix3d RigidBody::invInertiaWorld() const {
  const Eigen::Matrix3d R = orientation.toRotationMatrix();
  return R * inv_inertia_body_perkgm2.asDiagonal() * R.transpose();
}

void RigidBody::updateAabb() {
  const Eigen::Matrix3d R = orientation.toRotationMatrix();
  Eigen::Vector3d mn = Eigen::Vector3d::Constant(1e300), mx = Eigen::Vector3d::Constant(-1e300);
  for (const auto& piece : collision_pieces)
    for (const auto& v : piece.vertices_m) {
      const Eigen::Vector3d w = position_m + R * v;
      mn = mn.cwiseMin(w);
      mx = mx.cwiseMax(w);
    }
  if (collision_pieces.empty()) mn = mx = position_m;
  aabb_min_m = mn;
  aabb_max_m = mx;
}

}  // namespace icetank
