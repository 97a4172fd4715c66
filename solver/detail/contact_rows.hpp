#pragma once
// Constraint rows of the contacts (Metrikin Sec. 5.4, Fig. 19): per contact one normal row and two friction
// rows, with lever arms, effective masses and the target normal velocity precomputed once per step; per
// manifold the two solver bodies. The accumulated impulses live in ContactBuffers (warm start in, result out).
//
// Row j of body i is J = (-n^T, -(r_a x n)^T) for a and (n^T, (r_b x n)^T) for b, so J M^-1 J^T =
// 1/m_a + 1/m_b + (r_a x n) . I_a^-1 (r_a x n) + (r_b x n) . I_b^-1 (r_b x n) (the "normal mass" is its
// inverse). Isotropic friction steps both tangents with one scalar mass, 1 / lambda_max of the 2x2 tangent
// block K_t: then a sliding fixed point has the friction impulse exactly opposite to the slip (maximal
// dissipation; with the full K_t^-1 it would be opposite to K_t^-1 v_t, which is anisotropic), and the step
// is stable. The Pyramid option uses 1/K_11 and 1/K_22 per direction, as Bullet does.
#include "kernels/kernel.hpp"
#include "collision/contacts.hpp"
#include "solver/detail/solver_bodies.hpp"

#include <cmath>
#include <cstdint>

namespace icetank::solver_detail {

struct ContactRows {
  // Per manifold.
  Buffer<std::int64_t> manifold_offset{"solver.manifold_offset", 1};   // manifolds+1 entries into contacts
  Buffer<std::int64_t> body_a{"solver.manifold.body_a", 0};             // solver body index (copies remapped)
  Buffer<std::int64_t> body_b{"solver.manifold.body_b", 0};
  Buffer<double> change_Ns{"solver.manifold.change_Ns", 0};             // largest |dp| of the last sweep
  Buffer<double> scale_Ns{"solver.manifold.scale_Ns", 0};               // largest p_n after the last sweep
  // Per contact.
  Vec3Buffer ra_m{"solver.row.ra_m", 0};       // midpoint of the witness points - centre of mass a
  Vec3Buffer rb_m{"solver.row.rb_m", 0};
  Buffer<double> normal_mass_kg{"solver.row.normal_mass_kg", 0};
  Buffer<double> tangent_mass_kg{"solver.row.tangent_mass_kg", 0};    // 1 / lambda_max(K_t) (isotropic)
  Kokkos::View<double* [2]> axis_mass_kg{"solver.row.axis_mass_kg", 0};        // 1/K_11, 1/K_22 (pyramid)
  Buffer<double> mu{"solver.row.mu", 0};      // friction coefficient of this step: mu_s sticking, mu_k sliding
  Buffer<double> target_vn_mps{"solver.row.target_vn_mps", 0};   // restitution or speculative approach
  Buffer<double> split_target_mps{"solver.row.split_target_mps", 0};   // beta/dt * depth, 0 when skipped
  Buffer<double> pseudo_impulse_Ns{"solver.row.pseudo_impulse_Ns", 0};  // split-impulse accumulator

  std::int64_t manifolds = 0;
  std::int64_t contacts = 0;
};

// Splits the contacts into manifolds: runs of consecutive contacts with the same (body_a, body_b).
void buildManifolds(const ContactBuffers& contacts, ContactRows& rows);

// Fills the per-contact rows. `mu` and restitution come from world.contact[pair_kind]; body indices of each
// manifold must be set (and remapped to mass-splitting copies) before. Tangents that are not unit and
// orthogonal to the normal are replaced by a basis made from the normal (written back to `contacts`).
struct RowSettings {
  double dt_s = 0.01;
  double restitution_threshold_mps = 0.05;   // below this approach speed no bounce (resting contacts)
  double stick_speed_mps = 1e-3;             // tangential speed at the start of the step below which it sticks
  bool pyramid = false;                      // friction model (for the "ended inside the cone" test)
};

// Static or kinetic friction for this step (Sec. 5.4 with mu_s != mu_k, which the paper did not have): a
// contact sticks when its tangential relative speed at the start of the step (before this step's loads) is
// below the stick speed, or when the previous solve left its friction impulse strictly inside the static
// cone and not on the kinetic one (a sliding contact ends exactly on mu_k p_n, since friction is projected
// after the normal row of the same iteration).
ICETANK_KERNEL inline bool sticks(double speed_at_start_mps, double stick_speed_mps, double ratio_prev, double mu_s, double mu_k) {
  if (speed_at_start_mps < stick_speed_mps) return true;
  if (!(ratio_prev >= 0)) return false;   // no previous impulse
  const double tol = 1e-6;
  return ratio_prev < mu_s * (1 - tol) && std::abs(ratio_prev - mu_k) > tol * mu_k;
}
void prepareRows(const World& world, const SolverBodies& bodies, ContactBuffers& contacts, ContactRows& rows,
                 const RowSettings& settings);

// The body velocity change of impulse p applied at lever arm r of body i (skipped for non-dynamic bodies).
template <class V3, class Sym, class B, class U>
ICETANK_KERNEL inline void applyImpulse(const V3& v, const V3& w, const B& inv_m, const Sym& inv_i, const U& dyn,
                         std::int64_t i, const Eigen::Vector3d& r, const Eigen::Vector3d& p) {
  if (!dyn(i)) return;
  add3(v, i, inv_m(i) * p);
  add3(w, i, symMul(inv_i, i, r.cross(p)));
}

// Velocity of b relative to a at the contact: (v_b + w_b x r_b) - (v_a + w_a x r_a).
template <class V3>
ICETANK_KERNEL inline Eigen::Vector3d relativeVelocity(const V3& v, const V3& w, std::int64_t a, std::int64_t b,
                                        const Eigen::Vector3d& ra, const Eigen::Vector3d& rb) {
  return (load3(v, b) + load3(w, b).cross(rb)) - (load3(v, a) + load3(w, a).cross(ra));
}

}  // namespace icetank::solver_detail
