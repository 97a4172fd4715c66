#pragma once
// Time integration (Metrikin 2014, Sec. 5.6): semi-implicit (symplectic) Euler with a fixed step.
//
// The step is split in two so that the contact solver runs between them (Fig. 16): integrateVelocities
// turns the accumulated external loads into velocities (the solver then corrects them by impulses), and
// integratePositions moves bodies with the solved velocities, x += dt v and q += dt/2 (0, w) q (the paper's
// kinematic map H with G_i; renormalised every step).
//
// The gyroscopic term w x I w is treated implicitly, in the body frame where I is diagonal and constant:
// one Newton step on I (w2 - w1) + dt w2 x I w2 = dt tau, as in Catto, "Numerical methods", GDC 2015 (also
// Box2D v3 and Jolt). The explicit form gains energy and lets a free asymmetric body spin up; the implicit one
// keeps |L| bounded and a spin about a principal axis stays put (tests/kernels/test_integration.cpp).
//
// Who moves: floes with inv_mass > 0 and Dynamic rigid bodies get new velocities; Kinematic bodies (the towing
// carriage) and floes with inv_mass = 0 keep the velocity they were given but still move with it; Static
// bodies never move.
#include "kernels/kernel.hpp"
#include "kernels/world/world.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace icetank {

// v += dt f / m and the implicit-gyroscopic angular update for every dynamic floe and rigid body.
void integrateVelocities(World& world, double dt_s);

// x += dt v, q += dt/2 (0, w) q (renormalised) for every floe and every non-static rigid body.
void integratePositions(World& world, double dt_s);

// The floe-only and body-only parts of the two functions above (parallel kernels over the floes).
void integrateFloeVelocities(FloeBuffers& floes, double dt_s);
void integrateFloePositions(FloeBuffers& floes, double dt_s);
void integrateBodyVelocity(RigidBody& body, double dt_s);
void integrateBodyPosition(RigidBody& body, double dt_s);

// One Newton step of I (w2 - w1) + dt w2 x I w2 = dt tau in the body frame: principal moments I [kg m^2],
// body-frame angular velocity w1 [rad/s] and torque tau [N m]; returns w2 [rad/s].
ICETANK_KERNEL Eigen::Vector3d implicitGyroscopicStep(const Eigen::Vector3d& inertia_body_kgm2, const Eigen::Vector3d& omega_body_radps,
                                       const Eigen::Vector3d& torque_body_Nm, double dt_s);

// q advanced by dt/2 (0, w) q with world angular velocity w [rad/s], renormalised.
ICETANK_KERNEL Eigen::Quaterniond advanceOrientation(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega_world_radps, double dt_s);

// Centre height [m] of a floating slab of thickness h at rest: its draft is h rho_i / rho_w, so the centre
// sits h/2 - h rho_i / rho_w above the water plane. Needs 0 < rho_i < rho_w (std::invalid_argument otherwise).
double floeEquilibriumCenterZ(double thickness_m, double rho_ice_kgpm3, double rho_water_kgpm3);

}  // namespace icetank
