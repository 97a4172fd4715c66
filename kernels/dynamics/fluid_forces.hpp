#pragma once
// Fluid loads: buoyancy, form and skin drag, angular drag (Metrikin 2014, Sec. 5.3.1, after Catto 2006).
//
// The water fills the half-space z < 0 (world frame) with uniform density and a uniform current. For every
// face of a body's closed surface the part below z = 0 is clipped (kernels/detail/submerged_faces.hpp);
// the submerged volume V_sub and its centroid r_c (centre of buoyancy) are exact for any closed surface and
// any pose, and per face the submerged area A and its projection on the relative flow are summed:
//
//   f_buoy = -g rho_w V_sub
//   u_c    = v + Omega x (r_c - r_CoM) - v_current                 (velocity of r_c relative to the water)
//   f_drag = -1/2 rho_w |u_c| u_c (C_d A_proj + C_s A_sub),  A_proj = sum over faces of max(0, û·n) A
//   tau    = tau_drag + (r_c - r_CoM) x (f_buoy + f_drag)           (drag acts at the centre of buoyancy)
//   tau_drag = -m (V_sub / V) C_a l_avg^2 Omega                     (Catto, C_a in 1/s), or
//   tau_drag = -1/2 rho_w C_a A_sub l_avg^3 |Omega| Omega           (viscous, C_a non-dimensional)
//
// Drag is linearly implicit when a time step is given (implicit_drag_dt_s > 0): each drag is -k x with
// k >= 0 (x = u_c or Omega; k grows with |x| for the quadratic laws) and is applied as -k x / (1 + k dt / M),
// M the mass or the moment of inertia about the spin axis. That is the backward-Euler step of dx/dt = -k x / M
// with k frozen: identical to first order for small k dt / M, and it can never reverse x within a step. The
// explicit law made tiny wedges squeezed between hull and ice spin up with alternating sign until the run
// diverged (viscous model, level ice at 0.5 m); for the pure quadratic spin decay the step is even exact:
// w_{n+1} = w_n / (1 + c |w_n| dt / I) is the solution of I dw/dt = -c |w| w (tests/kernels/test_fluid_dynamics).
//
// The paper's per-triangle "velocity projection" is read here as the frontal area A_proj times |u|, which
// makes f_drag the usual quadratic law 1/2 rho C A u^2 (the printed formula is not dimensionally
// consistent). As in the paper, the faces are projected on the direction û of the centre-of-mass velocity
// relative to the water, which keeps this a single pass over the faces.
//
// Floes take a fast path without any triangle mesh: while the water plane crosses every vertical edge (a
// floating floe, the usual state) the sums are closed-form integrals over the outline
// (kernels/detail/floating_prism.hpp); otherwise the prism's top, bottom and side faces are clipped directly
// from the polygon outline (exact for tilted prisms and for cuts through the top or bottom face). A floe and
// a box mesh of the same shape give the same loads to round-off (tests/kernels/test_fluid_*).
#include "kernels/geometry/triangle_mesh.hpp"
#include "kernels/world/floes.hpp"
#include "kernels/world/rigid_body.hpp"
#include "kernels/world/world.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace icetank {

// Fluid load on one body and the submerged geometry it came from (world frame; torque about the CoM).
struct FluidLoad {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();             // buoyancy + drag
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();           // about the centre of mass
  Eigen::Vector3d buoyancy_N = Eigen::Vector3d::Zero();          // -g rho_w V_sub
  Eigen::Vector3d drag_N = Eigen::Vector3d::Zero();              // form + skin drag
  Eigen::Vector3d drag_torque_Nm = Eigen::Vector3d::Zero();      // angular drag alone
  double submerged_volume_m3 = 0;                                // V_sub
  Eigen::Vector3d center_of_buoyancy_m = Eigen::Vector3d::Zero();   // centroid of V_sub (CoM if V_sub = 0)
  double wetted_area_m2 = 0;                                     // A_sub
  double projected_area_m2 = 0;                                  // A_proj, faces meeting the relative flow
};

// Pose, velocity and the mass data the angular drag needs, for the free functions below.
struct FluidBodyState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();            // centre of mass = body origin, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity(); // body -> world
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();          // of the CoM, world
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();   // world
  double mass_kg = 0;                      // m of the Catto angular drag
  double total_volume_m3 = 0;              // V of the Catto angular drag (whole closed shape)
  double avg_length_m = 0;                 // l_avg = (dx + dy + dz) / 3 of the body-frame bounding box
  double implicit_dt_s = 0;                // > 0: linearly implicit drag over this step (header comment)
  Eigen::Vector3d inv_inertia_body_perkgm2 = Eigen::Vector3d::Zero();   // principal; for the implicit drag
};

// How a prism's submerged sums are computed: the closed form where it applies (default), or always the face
// clip (the reference, for tests and for the benchmark's baseline). Both are exact; they differ by round-off.
enum class PrismFluidPath { ClosedFormWhenFloating, AlwaysClip };

// Sec. 5.3.1 for a rigid body with a closed fluid mesh (body frame). Uses the body's cached
// fluid_mesh_volume_m3 and fluid_mesh_avg_length_m, or computes them when they are zero.
// A body without a fluid mesh gets a zero load.
// implicit_drag_dt_s > 0 makes the drag linearly implicit over that step for a dynamic body (header comment).
FluidLoad computeFluidLoad(const RigidBody& body, const Environment& env, double implicit_drag_dt_s = 0);

// The same for any closed, outward-wound triangle mesh given in the body frame.
FluidLoad computeMeshFluidLoad(const TriangleMesh& mesh_body_m, const FluidBodyState& state, const Environment& env);

// The same for a prism: CCW polygon (body frame, about the prism centre) extruded from z = -h/2 to +h/2.
FluidLoad computePrismFluidLoad(const Eigen::Vector2d* outline_body_m, int n_vertices, double thickness_m,
                                const FluidBodyState& state, const Environment& env,
                                PrismFluidPath path = PrismFluidPath::ClosedFormWhenFloating);

// The fluid load of floe i from the floe buffers (the scalar version of the kernel below, for tests and
// diagnostics).
FluidLoad computeFloeFluidLoad(const FloeBuffers& floes, std::int64_t i, const Environment& env,
                                PrismFluidPath path = PrismFluidPath::ClosedFormWhenFloating,
                                double implicit_drag_dt_s = 0);

// Parallel kernel "icetank::fluid::floes": ADDS gravity m g and the fluid load of every floe to force_N and
// torque_Nm. `materials` must hold every floe's material index (a precondition: ICETANK_ASSERT, and the World
// validation pass, kernels/world/world_validation.hpp);
// the mass comes from the floe buffers, which derived it from the floe's density on append.
// implicit_drag_dt_s: the step for the linearly implicit drag (0: explicit, as the paper).
void applyFloeGravityAndFluid(FloeBuffers& floes, const Environment& env, const std::vector<IceMaterial>& materials,
                              double implicit_drag_dt_s = 0,
                              PrismFluidPath path = PrismFluidPath::ClosedFormWhenFloating);

// Enclosed volume [m^3] of a closed, outward-wound mesh (signed tetrahedra; negative if wound inward).
double meshVolume(const TriangleMesh& mesh);

// l_avg of Sec. 5.3.1 [m]: one third of the sum of the body-frame bounding-box extents.
double meshAverageLength(const TriangleMesh& mesh);

}  // namespace icetank
