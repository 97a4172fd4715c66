#include "solver/detail/contact_rows.hpp"

#include "kernels/parallel.hpp"

#include <cassert>
#include <cmath>

namespace icetank::solver_detail {

namespace {

// A unit tangent orthogonal to n, from the world axis least aligned with n (continuous except where that
// choice flips, which only re-expresses the warm-start impulse in another basis of the same plane).
ICETANK_KERNEL Eigen::Vector3d tangentFromNormal(const Eigen::Vector3d& n) {
  const Eigen::Vector3d e = std::abs(n.x()) < 0.57735 ? Eigen::Vector3d::UnitX()
                            : std::abs(n.y()) < 0.57735 ? Eigen::Vector3d::UnitY()
                                                        : Eigen::Vector3d::UnitZ();
  return n.cross(e).normalized();
}

}  // namespace

void buildManifolds(const ContactBuffers& contacts, ContactRows& rows) {
  const std::int64_t n = contacts.size();
  rows.contacts = n;
  growWithHeadroom(rows.manifold_offset, n + 1);
  // One serial pass: a new manifold starts wherever the body pair changes (the narrow phase writes the
  // points of one manifold consecutively, collision/contacts.hpp).
  std::int64_t m = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    if (i == 0 || contacts.body_a(i) != contacts.body_a(i - 1) || contacts.body_b(i) != contacts.body_b(i - 1))
      rows.manifold_offset(m++) = i;
  }
  rows.manifold_offset(m) = n;
  rows.manifolds = m;
  growWithHeadroom(rows.body_a, m);
  growWithHeadroom(rows.body_b, m);
  growWithHeadroom(rows.change_Ns, m);
  growWithHeadroom(rows.scale_Ns, m);
  growWithHeadroom(rows.ra_m, n);
  growWithHeadroom(rows.rb_m, n);
  growWithHeadroom(rows.normal_mass_kg, n);
  growWithHeadroom(rows.tangent_mass_kg, n);
  growWithHeadroom(rows.axis_mass_kg, n);
  growWithHeadroom(rows.mu, n);
  growWithHeadroom(rows.target_vn_mps, n);
  growWithHeadroom(rows.split_target_mps, n);
  growWithHeadroom(rows.pseudo_impulse_Ns, n);
}

void prepareRows(const World& world, const SolverBodies& bodies, ContactBuffers& contacts, ContactRows& rows,
                 const RowSettings& settings) {
  const auto off = rows.manifold_offset;
  const auto ba = rows.body_a, bb = rows.body_b;
  const auto ra = rows.ra_m, rb = rows.rb_m;
  const auto nmass = rows.normal_mass_kg;
  const auto tmass = rows.tangent_mass_kg;
  const auto amass = rows.axis_mass_kg;
  const auto mu = rows.mu;
  const auto pn = contacts.impulse_normal_Ns, pt1 = contacts.impulse_tangent1_Ns, pt2 = contacts.impulse_tangent2_Ns;
  const auto dvl = bodies.dv_load_mps, dwl = bodies.dw_load_radps;
  const auto target = rows.target_vn_mps;
  const auto pa = contacts.point_a_m, pb = contacts.point_b_m;
  const auto nrm = contacts.normal, t1 = contacts.tangent1, t2 = contacts.tangent2;
  const auto depth = contacts.depth_m;
  const auto kind = contacts.pair_kind;
  const auto x = bodies.x_m, v = bodies.v_mps, w = bodies.w_radps;
  const auto im = bodies.inv_mass_perkg;
  const auto ii = bodies.inv_inertia_perkgm2;
  ContactProperties props[3] = {world.contact[0], world.contact[1], world.contact[2]};
  const double dt = settings.dt_s;
  const double thr = settings.restitution_threshold_mps;
  const double stick_speed = settings.stick_speed_mps;
  const bool pyramid = settings.pyramid;

  parallelFor("icetank::solver::prepare_rows", rows.manifolds, [=](Index m) {
    const std::int64_t a = ba(m), b = bb(m);
    for (std::int64_t i = off(m); i < off(m + 1); ++i) {
      const Eigen::Vector3d n = load3(nrm, i);
      Eigen::Vector3d u1 = load3(t1, i);
      if (std::abs(u1.norm() - 1.0) > 1e-6 || std::abs(u1.dot(n)) > 1e-6) u1 = tangentFromNormal(n);
      const Eigen::Vector3d u2 = n.cross(u1);
      store3(t1, i, u1);
      store3(t2, i, u2);
      // Both lever arms to the midpoint of the witness points (as Box2D's single anchor): the impulse pair
      // then has no couple (p_b - p_a) x P, so angular momentum is conserved exactly even with friction.
      const Eigen::Vector3d mid = 0.5 * (load3(pa, i) + load3(pb, i));
      const Eigen::Vector3d r_a = mid - load3(x, a);
      const Eigen::Vector3d r_b = mid - load3(x, b);
      store3(ra, i, r_a);
      store3(rb, i, r_b);
      const double lin = im(a) + im(b);
      // J M^-1 J^T for rows (d, d'): (1/m_a + 1/m_b) d.d' + (r_a x d) I_a^-1 (r_a x d') + (r_b x d) ...
      auto k = [&](const Eigen::Vector3d& d, const Eigen::Vector3d& e) {
        const Eigen::Vector3d rad = r_a.cross(d), rbd = r_b.cross(d);
        return lin * d.dot(e) + rad.dot(symMul(ii, a, r_a.cross(e))) + rbd.dot(symMul(ii, b, r_b.cross(e)));
      };
      const double kn = k(n, n);
      nmass(i) = kn > 0 ? 1.0 / kn : 0.0;
      const double k11 = k(u1, u1), k22 = k(u2, u2), k12 = k(u1, u2);
      const double half_sum = 0.5 * (k11 + k22), half_diff = 0.5 * (k11 - k22);
      const double lambda_max = half_sum + std::sqrt(half_diff * half_diff + k12 * k12);
      tmass(i) = lambda_max > 0 ? 1.0 / lambda_max : 0.0;
      amass(i, 0) = k11 > 0 ? 1.0 / k11 : 0.0;
      amass(i, 1) = k22 > 0 ? 1.0 / k22 : 0.0;
      assert(kind(i) < 3);
      const ContactProperties& cp = props[kind(i) < 3 ? kind(i) : 0];
      const Eigen::Vector3d vr0 = relativeVelocity(v, w, a, b, r_a, r_b) - relativeVelocity(dvl, dwl, a, b, r_a, r_b);
      const Eigen::Vector3d vt0 = vr0 - n.dot(vr0) * n;
      const double ratio = pn(i) > 0 ? (pyramid ? std::max(std::abs(pt1(i)), std::abs(pt2(i)))
                                                : std::sqrt(pt1(i) * pt1(i) + pt2(i) * pt2(i))) / pn(i)
                                     : -1.0;
      mu(i) = sticks(vt0.norm(), stick_speed, ratio, cp.static_friction, cp.kinetic_friction) ? cp.static_friction
                                                                                              : cp.kinetic_friction;
      // Target normal velocity: a separated (speculative) contact may close its gap within the step; a
      // touching one bounces with e when it approaches faster than the threshold, else comes to rest.
      const double vn0 = n.dot(relativeVelocity(v, w, a, b, r_a, r_b));
      if (depth(i) < 0)
        target(i) = depth(i) / dt;
      else if (vn0 < -thr)
        target(i) = -cp.restitution * vn0;
      else
        target(i) = 0;
    }
  });
}

}  // namespace icetank::solver_detail
