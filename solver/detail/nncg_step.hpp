#pragma once
// Conjugate-gradient acceleration of the projected Gauss-Seidel iterations: the nonsmooth nonlinear conjugate
// gradient method (NNCG) of Silcowitz, Niebe and Erleben (2010), "A nonsmooth nonlinear conjugate gradient
// method for interactive contact force problems", The Visual Computer 26(6-8), Alg. 1, on the sweep-ordered
// rows of pgs_rows.hpp (`<solver>nncg`, docs/solver.md "NNCG").
//
// Why: in a jammed pack a load crosses one contact per colour sweep and PGS behaves like a diffusion, its
// contraction rate near 1 - c / L^2 for a force chain of L floes (perf/RESULTS.md 12: 500-1000 iterations for
// 1 700 floes at the default tolerance, 2 000 = the cap for larger fields). NNCG treats the PGS step
// r_k = PGS(x_k) - x_k as the negative gradient and adds the Fletcher-Reeves direction:
//
//     x_(k+1) = PGS(x_k) + beta_k d_k,   d_(k+1) = r_k + beta_k d_k,   beta_k = |r_k|^2 / |r_(k-1)|^2,
//
// restarted (beta = 0) whenever beta > 1, i.e. when the PGS steps grow. The extrapolated impulses are not
// projected: the next sweep projects them, and the solve always ends on a plain PGS sweep (the caller skips
// the step after the last iteration and after convergence), so every returned impulse is feasible.
//
// The step is a sweep of its own over the manifold slots in the PGS schedule (a colour's manifolds share no
// dynamic body), so the body velocities follow the impulses exactly, v += M^-1 J^T (beta d), as in the PGS
// kernel; the sum |r_k|^2 is an ordered reduction of per-slot sums written by PgsVelocityKernel, so the
// method is deterministic at any thread count. Joint rows are not extrapolated (plain Gauss-Seidel).
#include "kernels/buffer.hpp"
#include "kernels/kernel.hpp"
#include "solver/detail/pgs_rows.hpp"
#include "solver/detail/solver_bodies.hpp"

#include <cstdint>

namespace icetank::solver_detail {

// Per contact slot: the impulses at the start of the iteration and the conjugate direction.
struct NncgState {
  Kokkos::View<double* [3]> previous_Ns{"solver.nncg.previous_Ns", 0};
  Kokkos::View<double* [3]> direction_Ns{"solver.nncg.direction_Ns", 0};
};

// Sizes the state for the rows of this step and starts it from the warm-started impulses (zero direction).
inline void startNncg(const PgsRows& rows, NncgState& s) {
  growWithHeadroom(s.previous_Ns, rows.contacts);
  growWithHeadroom(s.direction_Ns, rows.contacts);
  const auto p = rows.impulse_Ns, prev = s.previous_Ns, dir = s.direction_Ns;
  parallelFor("icetank::solver::nncg_start", rows.contacts, [=](Index j) {
    for (int c = 0; c < 3; ++c) {
      prev(j, c) = p(j, c);
      dir(j, c) = 0;
    }
  });
}

// The Fletcher-Reeves factor from this and the previous iteration's |r|^2, with the restart rule.
inline double nncgBeta(double step_squared, double previous_step_squared) {
  if (!(previous_step_squared > 0)) return 0;
  const double beta = step_squared / previous_step_squared;
  return beta > 1 ? 0 : beta;
}

// x += beta d on manifold slot m's contacts and on its bodies' velocities; d := r + beta d, with r the PGS
// step of this iteration (impulse minus the iteration's start); the start of the next iteration := x.
struct NncgStepKernel {
  Kokkos::View<std::int64_t* [3]> manifold;
  Kokkos::View<double* [PgsRow::kWidth]> row;
  Kokkos::View<double* [3]> impulse, previous, direction;
  Vec3Buffer v, w;
  Buffer<double> im;
  Buffer<std::uint8_t> dyn;
  double beta;

  NncgStepKernel(const PgsRows& r, const NncgState& s, const SolverBodies& b, double beta_k)
      : manifold(r.manifold), row(r.row), impulse(r.impulse_Ns), previous(s.previous_Ns), direction(s.direction_Ns),
        v(b.v_mps), w(b.w_radps), im(b.inv_mass_perkg), dyn(b.dynamic), beta(beta_k) {}

  ICETANK_KERNEL void operator()(std::int64_t m) const {
    SlotVelocities s(manifold(m, 0), manifold(m, 1), v, w, im);
    for (std::int64_t i = manifold(m, 2); i < manifold(m + 1, 2); ++i) {
      const double* r = &row(i, 0);
      for (int c = 0; c < 3; ++c) {
        const double step = impulse(i, c) - previous(i, c);
        const double dp = beta * direction(i, c);
        direction(i, c) = step + dp;
        impulse(i, c) += dp;
        previous(i, c) = impulse(i, c);
        // Record column 3c is the direction (n, t1, t2), kKa/kKb + 3c its responses (pgs_rows.hpp).
        if (dp != 0) s.apply(r, 3 * c, rowVector(r, 3 * c), dp);
      }
    }
    s.store(v, w, dyn);
  }
};

}  // namespace icetank::solver_detail
