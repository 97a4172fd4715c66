#pragma once
// External loads of one step (Metrikin 2014, Sec. 5.3): gravity, fluid forces, thrust, any other load.
// Every function ADDS to the force/torque accumulators (world frame, about the centre of mass) except
// clearLoads, which starts the step. Static and kinematic bodies may accumulate loads (for output: the
// hull load of a towed vessel), but only dynamic ones are moved by them (kernels/dynamics/integrate.hpp).
#include "kernels/dynamics/fluid_forces.hpp"
#include "kernels/world/world.hpp"

#include <Eigen/Core>

namespace icetank {

// Zeroes force_N and torque_Nm of every floe (parallel kernel) and of every rigid body.
void clearLoads(World& world);

// f += m g for every floe (parallel kernel "icetank::loads::floe_gravity"), without fluid loads.
void applyFloeGravity(FloeBuffers& floes, const Eigen::Vector3d& gravity_mps2);

// f += m g for every dynamic rigid body (static and kinematic bodies have no weight to carry).
void applyGravityToBodies(World& world);

// Buoyancy, drag and angular drag (Sec. 5.3.1) on every non-static rigid body with a fluid mesh;
// implicit_drag_dt_s > 0 makes the drag of dynamic bodies linearly implicit over that step
// (kernels/dynamics/fluid_forces.hpp).
void applyFluidToBodies(World& world, double implicit_drag_dt_s = 0);

// Gravity and fluid loads of the whole world: floes (one fused kernel) and rigid bodies. The simulation
// passes its time step, so drag is linearly implicit; 0 gives the paper's explicit drag.
void applyGravityAndFluid(World& world, double implicit_drag_dt_s = 0);

// Thrust given in the vessel frame [N, N m]: adds q * f and q * tau (the paper's R^T f with its
// world -> body R) at the centre of mass. The free-running and DP modes call it each step.
void applyThrust(RigidBody& body, const Eigen::Vector3d& force_body_N, const Eigen::Vector3d& torque_body_Nm);

// Adds a world-frame force [N] and torque [N m] about the centre of mass.
void applyExternalLoad(RigidBody& body, const Eigen::Vector3d& force_world_N, const Eigen::Vector3d& torque_world_Nm);

// Adds a world-frame force [N] acting at a world point [m] (its moment about the CoM follows).
void applyForceAtPoint(RigidBody& body, const Eigen::Vector3d& force_world_N, const Eigen::Vector3d& point_world_m);

}  // namespace icetank
