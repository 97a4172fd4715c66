#pragma once
// The rows of the projected Gauss-Seidel iterations in sweep order (issue 20: the jammed field, where the
// iterations are 93 % of the step).
//
// ContactRows and ContactBuffers are indexed by contact, and a colour takes every few manifolds of the
// contact order: one velocity sweep then read each row's 20-odd values from 15 arrays at scattered places,
// and every row re-read both bodies' velocities and inertia from memory and recomputed the angular response
// I^-1 (r x p) of each impulse (a cross product and a symmetric 3x3 product per body and row). Here the rows
// are laid out once per step in slots in the order the sweep visits them (colour 0's manifolds, colour 1's,
// ..., then the sequential part), so
//   - a colour is one contiguous range of manifold slots and each manifold's contacts one contiguous range of
//     contact slots: the sweep streams through memory and needs no order array (a colour's work is
//     `parallelFor` over a slot range);
//   - each contact slot carries the angular responses I_a^-1 (r_a x d) and I_b^-1 (r_b x d) of its three
//     directions d = n, t1, t2 (Bullet's and PhysX's solver rows do the same): applying an impulse dp along d
//     is then v += dp/m d, w += dp I^-1 (r x d), three products per body instead of eighteen;
//   - both bodies' velocities stay in registers across the manifold's rows and are written back once.
// The products are rounded in another order than the per-row I^-1 (r x (dp d)) they replaced, so the bits
// of a solve changed with this layout (docs/solver.md, "Sweep order and layout"); rows, projections and the
// order of the sweep are unchanged. Impulses are copied in after the warm start and out before the residual.
#include "kernels/parallel.hpp"
#include "solver/detail/contact_rows.hpp"
#include "solver/detail/solver_bodies.hpp"
#include "solver/graph_colouring.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace icetank::solver_detail {

struct PgsRows {
  // Per manifold slot, in sweep order.
  Buffer<std::int64_t> body_a{"solver.pgs.body_a", 0};        // solver body indices (copies remapped)
  Buffer<std::int64_t> body_b{"solver.pgs.body_b", 0};
  Buffer<std::int64_t> first{"solver.pgs.first", 1};          // slots+1 entries: first contact slot
  Buffer<double> change_Ns{"solver.pgs.change_Ns", 0};        // largest |dp| of the last sweep [N s]
  Buffer<double> scale_Ns{"solver.pgs.scale_Ns", 0};          // largest p_n after the last sweep [N s]
  // Per contact slot.
  Buffer<std::int64_t> contact{"solver.pgs.contact", 0};      // its row in ContactBuffers / ContactRows
  Vec3Buffer n{"solver.pgs.n", 0}, t1{"solver.pgs.t1", 0}, t2{"solver.pgs.t2", 0};
  Vec3Buffer ra_m{"solver.pgs.ra_m", 0}, rb_m{"solver.pgs.rb_m", 0};
  // Angular response per unit impulse along n, t1, t2: I_a^-1 (r_a x d) in columns 0-2, 3-5, 6-8 (zero for a
  // body that takes no impulses), the same for b.
  Kokkos::View<double* [9]> response_a{"solver.pgs.response_a", 0}, response_b{"solver.pgs.response_b", 0};
  Buffer<double> normal_mass_kg{"solver.pgs.normal_mass_kg", 0};
  Buffer<double> tangent_mass_kg{"solver.pgs.tangent_mass_kg", 0};
  Kokkos::View<double* [2]> axis_mass_kg{"solver.pgs.axis_mass_kg", 0};
  Buffer<double> mu{"solver.pgs.mu", 0}, target_vn_mps{"solver.pgs.target_vn_mps", 0};
  Buffer<double> limit_Ns{"solver.pgs.limit_Ns", 0};
  Buffer<double> pn{"solver.pgs.pn", 0}, pt1{"solver.pgs.pt1", 0}, pt2{"solver.pgs.pt2", 0};   // impulses [N s]

  std::int64_t slots = 0;                  // manifold slots: coloured, then sequential
  std::int64_t contacts = 0;               // contact slots
  std::vector<std::int64_t> colour_begin;  // colours+1 manifold-slot offsets; the sequential part follows
  std::int64_t colours() const { return static_cast<std::int64_t>(colour_begin.size()) - 1; }
};

// Lays out the manifolds of `colouring` (order, then sequential), copies their rows and computes the angular
// responses from the bodies' world inverse inertia; O(contacts).
void buildPgsRows(const Colouring& colouring, const ContactRows& rows, const ContactBuffers& contacts,
                  const SolverBodies& bodies, PgsRows& out);
// Copies the accumulated impulses between ContactBuffers and the slots (after the warm start, and back).
void loadPgsImpulses(PgsRows& rows, const ContactBuffers& contacts);
void storePgsImpulses(const PgsRows& rows, ContactBuffers& contacts);

// One projected Gauss-Seidel iteration over manifold slot `m`: normal rows, then friction with this
// iteration's normal impulse (Catto 2005 Sec. 7.2, as Bullet orders them), projected onto the cone mu p_n of
// this step (the disk for Isotropic, each tangent on its own for Pyramid).
struct PgsVelocityKernel {
  Buffer<std::int64_t> ba, bb, first;
  Buffer<double> change, scale;
  Vec3Buffer n, t1, t2, ra, rb;
  Kokkos::View<double* [9]> ka, kb;
  Buffer<double> nmass, tmass;
  Kokkos::View<double* [2]> amass;
  Buffer<double> mu, target, limit, pn, pt1, pt2;
  Vec3Buffer v, w;
  Buffer<double> im;
  Buffer<std::uint8_t> dyn;
  bool pyramid;

  PgsVelocityKernel(const PgsRows& r, const SolverBodies& b, bool pyramid_friction)
      : ba(r.body_a), bb(r.body_b), first(r.first), change(r.change_Ns), scale(r.scale_Ns), n(r.n), t1(r.t1),
        t2(r.t2), ra(r.ra_m), rb(r.rb_m), ka(r.response_a), kb(r.response_b), nmass(r.normal_mass_kg),
        tmass(r.tangent_mass_kg), amass(r.axis_mass_kg), mu(r.mu), target(r.target_vn_mps), limit(r.limit_Ns),
        pn(r.pn), pt1(r.pt1), pt2(r.pt2), v(b.v_mps), w(b.w_radps), im(b.inv_mass_perkg), dyn(b.dynamic),
        pyramid(pyramid_friction) {}

  // Column `c` (0: n, 3: t1, 6: t2) of a response row.
  static Eigen::Vector3d response(const Kokkos::View<double* [9]>& k, std::int64_t i, int c) {
    return {k(i, c), k(i, c + 1), k(i, c + 2)};
  }

  void operator()(std::int64_t m) const {
    const std::int64_t a = ba(m), b = bb(m);
    // A body that takes no impulses has zero inverse mass and zero responses: its local copy only ever adds
    // zeros, and it is not written back (many manifolds of one colour may share it).
    Eigen::Vector3d va = load3(v, a), wa = load3(w, a), vb = load3(v, b), wb = load3(w, b);
    const double ima = im(a), imb = im(b);
    // Impulse dp along direction d (response column c) on b, -dp on a.
    auto apply = [&](std::int64_t i, int c, const Eigen::Vector3d& d, double dp) {
      va -= (ima * dp) * d;
      wa -= dp * response(ka, i, c);
      vb += (imb * dp) * d;
      wb += dp * response(kb, i, c);
    };
    auto vrel = [&](const Eigen::Vector3d& r_a, const Eigen::Vector3d& r_b) -> Eigen::Vector3d {
      return (vb + wb.cross(r_b)) - (va + wa.cross(r_a));
    };
    double dmax = 0, pmax = 0;
    const std::int64_t begin = first(m), end = first(m + 1);
    for (std::int64_t i = begin; i < end; ++i) {
      const Eigen::Vector3d u = load3(n, i);
      const double vn = u.dot(vrel(load3(ra, i), load3(rb, i)));
      const double old = pn(i);
      const double p = std::min(std::max(old + nmass(i) * (target(i) - vn), 0.0), limit(i));
      pn(i) = p;
      dmax = std::max(dmax, std::abs(p - old));
      pmax = std::max(pmax, p);
      apply(i, 0, u, p - old);
    }
    for (std::int64_t i = begin; i < end; ++i) {
      const Eigen::Vector3d u1 = load3(t1, i), u2 = load3(t2, i), r_a = load3(ra, i), r_b = load3(rb, i);
      const Eigen::Vector3d vr = vrel(r_a, r_b);
      const double v1 = u1.dot(vr), v2 = u2.dot(vr);
      const double o1 = pt1(i), o2 = pt2(i);
      const double radius = mu(i) * pn(i);
      double q1, q2;
      if (!pyramid) {
        q1 = o1 - tmass(i) * v1;
        q2 = o2 - tmass(i) * v2;
        const double mag = std::sqrt(q1 * q1 + q2 * q2);
        if (mag > radius) {
          q1 *= radius / mag;
          q2 *= radius / mag;
        }
        const double d1 = q1 - o1, d2 = q2 - o2;
        const Eigen::Vector3d p = d1 * u1 + d2 * u2;
        va -= ima * p;
        wa -= d1 * response(ka, i, 3) + d2 * response(ka, i, 6);
        vb += imb * p;
        wb += d1 * response(kb, i, 3) + d2 * response(kb, i, 6);
        dmax = std::max(dmax, std::sqrt(d1 * d1 + d2 * d2));   // |dp_t|: impulses far below overflow
      } else {
        // Two-direction pyramid (the paper's choice, Sec. 7): each tangent on its own.
        q1 = o1 - amass(i, 0) * v1;
        q1 = std::min(std::max(q1, -radius), radius);
        apply(i, 3, u1, q1 - o1);
        const double v2b = u2.dot(vrel(r_a, r_b));
        q2 = o2 - amass(i, 1) * v2b;
        q2 = std::min(std::max(q2, -radius), radius);
        apply(i, 6, u2, q2 - o2);
        dmax = std::max(dmax, std::max(std::abs(q1 - o1), std::abs(q2 - o2)));
      }
      pt1(i) = q1;
      pt2(i) = q2;
    }
    if (dyn(a)) {
      store3(v, a, va);
      store3(w, a, wa);
    }
    if (dyn(b)) {
      store3(v, b, vb);
      store3(w, b, wb);
    }
    change(m) = dmax;
    scale(m) = pmax;
  }
};

// One sweep of `kernel(slot)`: each colour's slot range in parallel, in colour order, then the sequential
// slots in order (the schedule of contact_solver.hpp; a colour's manifolds share no counting body).
template <class Kernel>
void sweepPgsRows(const PgsRows& rows, const Kernel& kernel) {
  const std::int64_t colours = rows.colours();
  for (std::int64_t c = 0; c < colours; ++c) {
    const std::int64_t begin = rows.colour_begin[static_cast<std::size_t>(c)];
    const std::int64_t count = rows.colour_begin[static_cast<std::size_t>(c) + 1] - begin;
    parallelFor("icetank::solver::colour", count, [&](Index k) { kernel(begin + k); });
  }
  for (std::int64_t m = rows.colour_begin[static_cast<std::size_t>(colours)]; m < rows.slots; ++m) kernel(m);
}

}  // namespace icetank::solver_detail
