#pragma once
// Split-impulse position correction (Metrikin Sec. 5.6, after Bullet): the penetrations left after the
// position update are removed by solving, with the same coloured Gauss-Seidel sweep, the LCP
//   J M^-1 J^T p* >= beta/dt * depth  _|_  p* >= 0
// for pseudo impulses p*, whose pseudo velocities u* = M^-1 J^T p* move the positions only (r += dt H u*).
// The real velocities never see p*, so pushing bodies apart adds no kinetic energy (unlike Baumgarte
// stabilisation, which the paper found to "explode" ice fields).
//
// beta = min(beta0, 1 - p_n / p_lim) per contact: a contact whose normal impulse of the velocity solve
// reached its crushing limit p_lim is being resolved by crushing, not by pushing, so it gets no correction
// (p_n is the velocity solve's impulse; the paper's p*_n there can only mean that one, since the pseudo
// impulse has no relation to p_lim). Contacts with position_correction == 0 (breakable floe - vessel) are
// left out, as the paper does to keep the ice-breaking loads clean. The ContactSolver runs it
// (ContactSolver::correctPositions); this header holds the pieces that are not the sweep.
#include "kernels/buffer.hpp"
#include "kernels/world/world.hpp"
#include "solver/detail/solver_bodies.hpp"

#include <cmath>

namespace icetank {

// Error reduction parameter of one contact: min(beta0, 1 - p_n / p_lim), clamped to [0, beta0].
ICETANK_KERNEL inline double splitImpulseBeta(double beta0, double normal_impulse_Ns, double impulse_limit_Ns) {
  double beta = beta0;
  if (std::isfinite(impulse_limit_Ns)) {
    const double b = impulse_limit_Ns > 0 ? 1.0 - normal_impulse_Ns / impulse_limit_Ns : 0.0;
    beta = b < beta ? b : beta;
  }
  return beta > 0 ? beta : 0.0;
}

namespace solver_detail {

// r += dt * u* for every dynamic body: positions by the pseudo velocity, orientations by the exact rotation
// of the pseudo angular velocity over dt (the quaternion stays unit; Sec. 5.6's H map to first order).
void applyPseudoVelocities(World& world, const SolverBodies& bodies, const Vec3Buffer& pseudo_v,
                           const Vec3Buffer& pseudo_w, double dt_s);

}  // namespace solver_detail

}  // namespace icetank
