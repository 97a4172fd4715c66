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
//   - both bodies' velocities stay in registers across the manifold's rows and are written back once;
//   - what one row's update reads is one record (PgsRow columns) of one View, its impulses another: a handful
//     of base pointers instead of 25 Views, so the kernel neither spills them nor multiplies 15 strides.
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

// Columns of a contact slot's record (read-only during the iterations).
struct PgsRow {
  static constexpr int kN = 0, kT1 = 3, kT2 = 6;   // normal and tangents (world)
  static constexpr int kRa = 9, kRb = 12;          // lever arms from the centres of mass [m]
  static constexpr int kKa = 15, kKb = 24;         // I^-1 (r x d) for d = n, t1, t2 (zero: no impulses)
  static constexpr int kNormalMass = 33, kTangentMass = 34, kAxisMass = 35;   // [kg]; kAxisMass: 2 columns
  static constexpr int kMu = 37, kTarget = 38, kLimit = 39;                  // -, [m/s], [N s]
  static constexpr int kWidth = 40;
};

struct PgsRows {
  // Per manifold slot, in sweep order: solver bodies a, b (copies remapped) and the first contact slot
  // (slots+1 rows; the last holds only the end).
  Kokkos::View<std::int64_t* [3]> manifold{"solver.pgs.manifold", 1};
  // Largest |dp|, largest p_n, and the sum of dp^2 over the slot's impulses (NNCG's |r|^2, nncg_step.hpp).
  Kokkos::View<double* [3]> change_scale_Ns{"solver.pgs.change_scale_Ns", 0};
  // Per contact slot.
  Buffer<std::int64_t> contact{"solver.pgs.contact", 0};                       // its row in ContactBuffers
  Kokkos::View<double* [PgsRow::kWidth]> row{"solver.pgs.row", 0};              // PgsRow columns
  Kokkos::View<double* [3]> impulse_Ns{"solver.pgs.impulse_Ns", 0};            // p_n, p_t1, p_t2

  std::int64_t slots = 0;                  // manifold slots: coloured, then sequential
  std::int64_t contacts = 0;               // contact slots
  std::vector<std::int64_t> colour_begin;  // colours+1 manifold-slot offsets; the sequential part follows
  std::int64_t colours() const { return static_cast<std::int64_t>(colour_begin.size()) - 1; }
};

// Lays out the manifolds of `colouring` in its slot order (`slot_manifold`: the manifold of each slot, the
// colours' order then the sequential part), copies their rows and computes the angular responses from the
// bodies' world inverse inertia; O(contacts).
void buildPgsRows(const Colouring& colouring, const Buffer<std::int64_t>& slot_manifold, const ContactRows& rows,
                  const ContactBuffers& contacts, const SolverBodies& bodies, PgsRows& out);
// Copies the accumulated impulses between ContactBuffers and the slots (after the warm start, and back).
void loadPgsImpulses(PgsRows& rows, const ContactBuffers& contacts);
void storePgsImpulses(const PgsRows& rows, ContactBuffers& contacts);

// One projected Gauss-Seidel iteration over manifold slot `m`: normal rows, then friction with this
// iteration's normal impulse (Catto 2005 Sec. 7.2, as Bullet orders them), projected onto the cone mu p_n of
// this step (the disk for Isotropic, each tangent on its own for Pyramid).
// Three consecutive columns of a slot's record as a vector (a direction, an arm, a response).
ICETANK_KERNEL inline Eigen::Vector3d rowVector(const double* r, int c) { return {r[c], r[c + 1], r[c + 2]}; }

// The two bodies of a manifold slot in registers for all of the slot's rows: loaded once, changed by impulses
// along the rows' directions, written back once (PgsVelocityKernel, NncgStepKernel in nncg_step.hpp). A body
// that takes no impulses has zero inverse mass and zero responses: its copy only ever adds zeros, and it is not
// written back (many manifolds of one colour may share it).
struct SlotVelocities {
  std::int64_t a, b;
  Eigen::Vector3d va, wa, vb, wb;
  double ima, imb;

  ICETANK_KERNEL SlotVelocities(std::int64_t body_a, std::int64_t body_b, const Vec3Buffer& v, const Vec3Buffer& w,
                                const Buffer<double>& im)
      : a(body_a), b(body_b), va(load3(v, body_a)), wa(load3(w, body_a)), vb(load3(v, body_b)),
        wb(load3(w, body_b)), ima(im(body_a)), imb(im(body_b)) {}

  // Impulse dp along direction d (its responses at record column c) on b, -dp on a.
  ICETANK_KERNEL void apply(const double* r, int c, const Eigen::Vector3d& d, double dp) {
    va -= (ima * dp) * d;
    wa -= dp * rowVector(r, PgsRow::kKa + c);
    vb += (imb * dp) * d;
    wb += dp * rowVector(r, PgsRow::kKb + c);
  }
  ICETANK_KERNEL Eigen::Vector3d relative(const Eigen::Vector3d& r_a, const Eigen::Vector3d& r_b) const {
    return (vb + wb.cross(r_b)) - (va + wa.cross(r_a));
  }
  ICETANK_KERNEL void store(const Vec3Buffer& v, const Vec3Buffer& w, const Buffer<std::uint8_t>& dyn) const {
    if (dyn(a)) {
      store3(v, a, va);
      store3(w, a, wa);
    }
    if (dyn(b)) {
      store3(v, b, vb);
      store3(w, b, wb);
    }
  }
};

struct PgsVelocityKernel {
  Kokkos::View<std::int64_t* [3]> manifold;
  Kokkos::View<double* [3]> change_scale;
  Kokkos::View<double* [PgsRow::kWidth]> row;
  Kokkos::View<double* [3]> impulse;
  Vec3Buffer v, w;
  Buffer<double> im;
  Buffer<std::uint8_t> dyn;
  bool pyramid;

  PgsVelocityKernel(const PgsRows& r, const SolverBodies& b, bool pyramid_friction)
      : manifold(r.manifold), change_scale(r.change_scale_Ns), row(r.row), impulse(r.impulse_Ns), v(b.v_mps),
        w(b.w_radps), im(b.inv_mass_perkg), dyn(b.dynamic), pyramid(pyramid_friction) {}

  ICETANK_KERNEL void operator()(std::int64_t m) const {
    using R = PgsRow;
    SlotVelocities s(manifold(m, 0), manifold(m, 1), v, w, im);
    double dmax = 0, pmax = 0, step_squared = 0;
    const std::int64_t begin = manifold(m, 2), end = manifold(m + 1, 2);
    // LayoutRight: the columns of one slot are contiguous.
    for (std::int64_t i = begin; i < end; ++i) {
      const double* r = &row(i, 0);
      double* p_i = &impulse(i, 0);
      const Eigen::Vector3d u = rowVector(r, R::kN);
      const double vn = u.dot(s.relative(rowVector(r, R::kRa), rowVector(r, R::kRb)));
      const double old = p_i[0];
      const double p = std::min(std::max(old + r[R::kNormalMass] * (r[R::kTarget] - vn), 0.0), r[R::kLimit]);
      p_i[0] = p;
      dmax = std::max(dmax, std::abs(p - old));
      pmax = std::max(pmax, p);
      step_squared += (p - old) * (p - old);
      s.apply(r, 0, u, p - old);
    }
    for (std::int64_t i = begin; i < end; ++i) {
      const double* r = &row(i, 0);
      double* p_i = &impulse(i, 0);
      const Eigen::Vector3d u1 = rowVector(r, R::kT1), u2 = rowVector(r, R::kT2), r_a = rowVector(r, R::kRa), r_b = rowVector(r, R::kRb);
      const Eigen::Vector3d vr = s.relative(r_a, r_b);
      const double v1 = u1.dot(vr), v2 = u2.dot(vr);
      const double o1 = p_i[1], o2 = p_i[2];
      const double radius = r[R::kMu] * p_i[0];
      double q1, q2;
      if (!pyramid) {
        q1 = o1 - r[R::kTangentMass] * v1;
        q2 = o2 - r[R::kTangentMass] * v2;
        const double mag = std::sqrt(q1 * q1 + q2 * q2);
        if (mag > radius) {
          q1 *= radius / mag;
          q2 *= radius / mag;
        }
        const double d1 = q1 - o1, d2 = q2 - o2;
        const Eigen::Vector3d p = d1 * u1 + d2 * u2;
        s.va -= s.ima * p;
        s.wa -= d1 * rowVector(r, R::kKa + 3) + d2 * rowVector(r, R::kKa + 6);
        s.vb += s.imb * p;
        s.wb += d1 * rowVector(r, R::kKb + 3) + d2 * rowVector(r, R::kKb + 6);
        dmax = std::max(dmax, std::sqrt(d1 * d1 + d2 * d2));   // |dp_t|: impulses far below overflow
        step_squared += d1 * d1 + d2 * d2;
      } else {
        // Two-direction pyramid (the paper's choice, Sec. 7): each tangent on its own.
        q1 = o1 - r[R::kAxisMass] * v1;
        q1 = std::min(std::max(q1, -radius), radius);
        s.apply(r, 3, u1, q1 - o1);
        const double v2b = u2.dot(s.relative(r_a, r_b));
        q2 = o2 - r[R::kAxisMass + 1] * v2b;
        q2 = std::min(std::max(q2, -radius), radius);
        s.apply(r, 6, u2, q2 - o2);
        dmax = std::max(dmax, std::max(std::abs(q1 - o1), std::abs(q2 - o2)));
        step_squared += (q1 - o1) * (q1 - o1) + (q2 - o2) * (q2 - o2);
      }
      p_i[1] = q1;
      p_i[2] = q2;
    }
    s.store(v, w, dyn);
    change_scale(m, 0) = dmax;
    change_scale(m, 1) = pmax;
    change_scale(m, 2) = step_squared;
  }
};

// Manifold slots per task of a colour. parallelFor runs ranges of up to 256 items inline (right for kernels of
// a few ns per item); one PGS manifold update costs ~0.3 us, so a colour of 100-256 manifolds (the later
// colours of a jammed field of 10^3 floes) is 30-80 us of work that one thread did alone. In the 1717-floe
// jammed benchmark 23.5 % of the sweep's instructions ran outside TBB's parallel part with the cutoff, 12.5 %
// (the sequential vessel part, mostly) in blocks of 32 (perf/RESULTS.md 12.1).
inline constexpr Index kColourBlock = 32;

// One sweep of `kernel(slot)`: each colour's slot range in parallel, in colour order, then the sequential
// slots in order (the schedule of contact_solver.hpp; a colour's manifolds share no counting body, so the
// blocks may run in any order and on any thread with the same result).
// The colour bounds are launch parameters read on the host; the block body holds the kernel (Views) by value,
// as a device launch copies it. Those copies, one per colour and iteration, skip the Views' reference counts
// (as ContactSolver::sweep's do): the kernel outlives the sweep and nothing is allocated here.
template <class Kernel>
void sweepPgsRows(const PgsRows& rows, const Kernel& kernel) {
  const detail::ViewTrackingOff no_tracking;
  const std::int64_t colours = rows.colours();
  for (std::int64_t c = 0; c < colours; ++c) {
    const std::int64_t begin = rows.colour_begin[static_cast<std::size_t>(c)];
    const std::int64_t count = rows.colour_begin[static_cast<std::size_t>(c) + 1] - begin;
    parallelForBlocks("icetank::solver::colour", count, kColourBlock, [=](Index b, Index e) {
      for (Index k = b; k < e; ++k) kernel(begin + k);
    });
  }
  for (std::int64_t m = rows.colour_begin[static_cast<std::size_t>(colours)]; m < rows.slots; ++m) kernel(m);
}

}  // namespace icetank::solver_detail
