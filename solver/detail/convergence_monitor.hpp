#pragma once
// Error control of the contact solve (docs/solver.md, "Iteration and residual"): an a-posteriori estimate
// of the impulse error left after an iteration, relative to the largest impulse of the step.
//
// Projected Gauss-Seidel converges linearly once the active set settles: the impulse change of iteration k
// shrinks like d_k = rho d_(k-1). The error left after iteration k is then the sum of all later changes,
// d_k rho / (1 - rho) <= d_k / (1 - rho). rho is the geometric mean rate over the last kWindow iterations,
// (d_k / d_(k-w))^(1/w): one ratio alone is noisy (a red-black sweep alternates, APGD's momentum oscillates)
// and underestimated the error of a 20-floe chain four times. It is capped at 0.99, so a stalled or growing
// iteration (an infeasible contact problem, a cycling one) gets a strict estimate and never stops by the
// tolerance. A criterion on d_k alone would stop a slowly converging chain of floes while most of the load
// has not yet reached the wall (tests/solver/test_convergence_oracles.cpp).
//
// The scale is the largest normal (or joint) impulse of the step: the estimate is dimensionless and means
// the same at model and full scale (all impulses scale alike under Froude scaling), and the largest loads,
// those on the hull, are then accurate to the tolerance.
#include <algorithm>
#include <cmath>
#include <limits>

namespace icetank::solver_detail {

class ConvergenceMonitor {
 public:
  static constexpr double kMaxRate = 0.99;
  static constexpr int kWindow = 8;

  // Records one iteration's largest impulse change and impulse scale [N s]; true when the estimated relative
  // error is at most `tolerance`. Until two changes are known only a solve that changed nothing stops.
  bool converged(double change_Ns, double scale_Ns, double tolerance) {
    const int k = count_++;
    const double oldest = k >= kWindow ? history_[k % kWindow] : history_[0];
    const int span = k >= kWindow ? kWindow : k;   // iterations between `oldest` and this one
    history_[k % kWindow] = change_Ns;
    if (change_Ns <= 0) {
      relative_error_ = 0;
      return true;
    }
    if (span == 0 || !(scale_Ns > 0)) {
      relative_error_ = std::numeric_limits<double>::infinity();
      return false;
    }
    const double rate = oldest > 0 ? std::min(std::pow(change_Ns / oldest, 1.0 / span), kMaxRate) : kMaxRate;
    relative_error_ = change_Ns / ((1 - rate) * scale_Ns);
    return relative_error_ <= tolerance;
  }
  double relativeError() const { return relative_error_; }

 private:
  double history_[kWindow] = {};
  int count_ = 0;
  double relative_error_ = std::numeric_limits<double>::infinity();
};

}  // namespace icetank::solver_detail
