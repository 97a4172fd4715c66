#include "kernels/dynamics/external_loads.hpp"

#include "kernels/parallel.hpp"

namespace icetank {

void clearLoads(World& world) {
  const auto force = world.floes.force_N, torque = world.floes.torque_Nm;
  parallelFor("icetank::loads::clear", world.floes.size(), [=](Index i) {
    for (int c = 0; c < 3; ++c) {
      force(i, c) = 0.0;
      torque(i, c) = 0.0;
    }
  });
  for (RigidBody& b : world.bodies) {
    b.force_N.setZero();
    b.torque_Nm.setZero();
  }
}

void applyFloeGravity(FloeBuffers& floes, const Eigen::Vector3d& gravity_mps2) {
  const auto force = floes.force_N;
  const auto mass = floes.mass_kg;
  const Eigen::Vector3d g = gravity_mps2;
  parallelFor("icetank::loads::floe_gravity", floes.size(), [=](Index i) {
    for (int c = 0; c < 3; ++c) force(i, c) += mass(i) * g[c];
  });
}

void applyGravityToBodies(World& world) {
  for (RigidBody& b : world.bodies)
    if (b.isDynamic()) b.force_N += b.mass_kg * world.env.gravity_mps2;
}

void applyFluidToBodies(World& world, double implicit_drag_dt_s) {
  for (RigidBody& b : world.bodies) {
    if (b.motion == MotionType::Static || !b.fluid_mesh) continue;
    const FluidLoad load = computeFluidLoad(b, world.env, b.isDynamic() ? implicit_drag_dt_s : 0.0);
    b.force_N += load.force_N;
    b.torque_Nm += load.torque_Nm;
  }
}

void applyGravityAndFluid(World& world, double implicit_drag_dt_s) {
  applyFloeGravityAndFluid(world.floes, world.env, world.ice_materials, implicit_drag_dt_s);
  applyGravityToBodies(world);
  applyFluidToBodies(world, implicit_drag_dt_s);
}

void applyThrust(RigidBody& body, const Eigen::Vector3d& force_body_N, const Eigen::Vector3d& torque_body_Nm) {
  // Sec. 5.3: the paper's R maps world -> body, so its R^T f is our body -> world rotation q * f.
  body.force_N += body.orientation * force_body_N;
  body.torque_Nm += body.orientation * torque_body_Nm;
}

void applyExternalLoad(RigidBody& body, const Eigen::Vector3d& force_world_N, const Eigen::Vector3d& torque_world_Nm) {
  body.force_N += force_world_N;
  body.torque_Nm += torque_world_Nm;
}

void applyForceAtPoint(RigidBody& body, const Eigen::Vector3d& force_world_N, const Eigen::Vector3d& point_world_m) {
  body.force_N += force_world_N;
  body.torque_Nm += (point_world_m - body.position_m).cross(force_world_N);
}

}  // namespace icetank
