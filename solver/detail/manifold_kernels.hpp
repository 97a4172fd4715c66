#pragma once
// The per-manifold work of the projected Gauss-Seidel sweep over the contact-ordered rows (Metrikin Sec. 5.4;
// Catto 2005 Sec. 7.2): warm start, the split-impulse iteration (Sec. 5.6) and the complementarity residual.
// The velocity iterations themselves, which run hundreds of times per step, read rows laid out in sweep
// order (solver/detail/pgs_rows.hpp). Plain functors over views: a colour's manifolds touch disjoint dynamic
// bodies, so parallelFor over them writes each body from one manifold only.
#include "kernels/kernel.hpp"
#include "solver/detail/contact_rows.hpp"

#include <algorithm>
#include <cmath>

namespace icetank::solver_detail {

// Views one sweep over manifolds needs (copied by value into the kernels).
struct SweepViews {
  Buffer<std::int64_t> off, ba, bb;
  Buffer<double> change;          // per manifold: largest impulse change of the last sweep [N s]
  Buffer<double> scale;           // per manifold: largest normal impulse after the last sweep [N s]
  Vec3Buffer ra, rb, n, t1, t2;
  Buffer<double> nmass;
  Buffer<double> tmass;
  Kokkos::View<double* [2]> amass;
  Buffer<double> mu, target, limit;
  Buffer<double> pn, pt1, pt2;     // accumulated impulses (ContactBuffers columns)
  Vec3Buffer v, w;                 // velocities being solved (real or pseudo)
  Buffer<double> im;
  SymBuffer ii;
  Buffer<std::uint8_t> dyn;

  SweepViews(const ContactRows& r, const ContactBuffers& c, const SolverBodies& b, const Vec3Buffer& vel,
             const Vec3Buffer& ang)
      : off(r.manifold_offset), ba(r.body_a), bb(r.body_b), change(r.change_Ns), scale(r.scale_Ns),
        ra(r.ra_m), rb(r.rb_m),
        n(c.normal), t1(c.tangent1), t2(c.tangent2), nmass(r.normal_mass_kg), tmass(r.tangent_mass_kg),
        amass(r.axis_mass_kg), mu(r.mu), target(r.target_vn_mps),
        limit(c.impulse_limit_Ns), pn(c.impulse_normal_Ns), pt1(c.impulse_tangent1_Ns),
        pt2(c.impulse_tangent2_Ns), v(vel), w(ang), im(b.inv_mass_perkg), ii(b.inv_inertia_perkgm2),
        dyn(b.dynamic) {}

  ICETANK_KERNEL void apply(std::int64_t a, std::int64_t b, std::int64_t i, const Eigen::Vector3d& p) const {
    applyImpulse(v, w, im, ii, dyn, a, load3(ra, i), Eigen::Vector3d(-p));
    applyImpulse(v, w, im, ii, dyn, b, load3(rb, i), p);
  }
  ICETANK_KERNEL Eigen::Vector3d vrel(std::int64_t a, std::int64_t b, std::int64_t i) const {
    return relativeVelocity(v, w, a, b, load3(ra, i), load3(rb, i));
  }
};

// Warm start (Sec. 5.4, "the so-called warm-starting"): scale the previous impulses, bring them back into the
// admissible set of the solve (0 <= p_n <= limit, tangential inside this step's friction disc, or box for the
// pyramid) and apply them.
struct WarmStartKernel {
  SweepViews s;
  double factor;
  bool pyramid;
  ICETANK_KERNEL void operator()(std::int64_t m) const {
    const std::int64_t a = s.ba(m), b = s.bb(m);
    for (std::int64_t i = s.off(m); i < s.off(m + 1); ++i) {
      double p = std::min(std::max(factor * s.pn(i), 0.0), s.limit(i));
      if (!(p == p)) p = 0;   // NaN from 0 * inf never reaches the solve
      double q1 = factor * s.pt1(i), q2 = factor * s.pt2(i);
      const double lim = s.mu(i) * p;
      if (pyramid) {
        // The same admissible set as the solve: each tangent on its own (a disc here would shrink a
        // diagonal impulse by up to sqrt(2) and cost the iterations to rebuild it).
        q1 = std::min(std::max(q1, -lim), lim);
        q2 = std::min(std::max(q2, -lim), lim);
      } else {
        const double mag = std::sqrt(q1 * q1 + q2 * q2);
        if (mag > lim) {
          const double f = mag > 0 ? lim / mag : 0.0;
          q1 *= f;
          q2 *= f;
        }
      }
      s.pn(i) = p;
      s.pt1(i) = q1;
      s.pt2(i) = q2;
      s.apply(a, b, i, p * load3(s.n, i) + q1 * load3(s.t1, i) + q2 * load3(s.t2, i));
    }
  }
};

// Largest complementarity violation of a manifold's rows at the current velocities [m/s] (docs/solver.md):
// normal: p_n = 0 needs v_n >= target, 0 < p_n < limit needs v_n = target, p_n = limit needs v_n <= target;
// friction: inside the cone v_t = 0, on its boundary v_t opposite to the friction impulse.
struct ResidualKernel {
  SweepViews s;
  bool pyramid;
  ICETANK_KERNEL static double slideViolation(double v, double q) {   // one tangent of the pyramid
    return q > 0 ? std::max(v, 0.0) : std::max(-v, 0.0);
  }
  ICETANK_KERNEL double operator()(std::int64_t m) const {
    const std::int64_t a = s.ba(m), b = s.bb(m);
    double r = 0;
    for (std::int64_t i = s.off(m); i < s.off(m + 1); ++i) {
      const Eigen::Vector3d vr = s.vrel(a, b, i);
      const double vn = load3(s.n, i).dot(vr) - s.target(i);
      const double p = s.pn(i), lim = s.limit(i);
      double e = p <= 0 ? std::max(-vn, 0.0) : p >= lim ? std::max(vn, 0.0) : std::abs(vn);
      if (p > 0) {
        const double v1 = load3(s.t1, i).dot(vr), v2 = load3(s.t2, i).dot(vr);
        const double q1 = s.pt1(i), q2 = s.pt2(i);
        const double slide = s.mu(i) * p, tol = 1e-9 * std::max(slide, 1e-300);
        if (pyramid) {
          for (int k = 0; k < 2; ++k) {
            const double q = k == 0 ? q1 : q2, vt = k == 0 ? v1 : v2;
            e = std::max(e, std::abs(std::abs(q) - slide) <= tol ? slideViolation(vt, q) : std::abs(vt));
          }
        } else {
          const double mag = std::sqrt(q1 * q1 + q2 * q2), vt = std::sqrt(v1 * v1 + v2 * v2);
          double et = vt;   // sticking: v_t = 0
          if (std::abs(mag - slide) <= tol && mag > 0) {
            // Sliding: v_t + |v_t| q/|q| = 0 (friction opposes the slip).
            et = std::min(et, std::hypot(v1 + vt * q1 / mag, v2 + vt * q2 / mag));
          }
          e = std::max(e, et);
        }
      }
      r = std::max(r, e);
    }
    return r;
  }
};

// One split-impulse iteration (Sec. 5.6): normal rows only, on the pseudo velocities, towards
// v*_n >= beta/dt * depth, with a non-negative accumulated pseudo impulse. Touching contacts (depth <= 0)
// keep v*_n >= 0, so pushing one overlap out never drives a body into its other neighbours.
struct SplitImpulseKernel {
  SweepViews s;               // v, w are the pseudo velocities
  Buffer<double> split_target, pseudo;
  ICETANK_KERNEL void operator()(std::int64_t m) const {
    const std::int64_t a = s.ba(m), b = s.bb(m);
    double change = 0;
    for (std::int64_t i = s.off(m); i < s.off(m + 1); ++i) {
      const double t = split_target(i);
      if (t < 0) continue;   // correction disabled for this contact (breakable floe - vessel, Sec. 5.6)
      const Eigen::Vector3d n = load3(s.n, i);
      const double vn = n.dot(s.vrel(a, b, i));
      const double old = pseudo(i);
      const double p = std::max(old + s.nmass(i) * (t - vn), 0.0);
      pseudo(i) = p;
      change = std::max(change, std::abs(p - old));
      s.apply(a, b, i, (p - old) * n);
    }
    s.change(m) = change;
  }
};

}  // namespace icetank::solver_detail
