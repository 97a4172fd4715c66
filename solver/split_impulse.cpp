#include "solver/split_impulse.hpp"

#include "kernels/parallel.hpp"
#include "solver/contact_solver.hpp"
#include "solver/detail/manifold_kernels.hpp"

#include <cmath>

namespace icetank {

using namespace solver_detail;

namespace {

// q <- exp(w dt / 2) q: the rotation by angle |w| dt about w, applied in the world frame.
ICETANK_KERNEL Eigen::Quaterniond rotate(const Eigen::Quaterniond& q, const Eigen::Vector3d& w, double dt) {
  const double angle = w.norm() * dt;
  if (!(angle > 0)) return q;
  return (Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized())) * q).normalized();
}

}  // namespace

namespace solver_detail {

void applyPseudoVelocities(World& world, const SolverBodies& bodies, const Vec3Buffer& pv, const Vec3Buffer& pw,
                           double dt_s) {
  FloeBuffers& f = world.floes;
  const auto x = f.position_m;
  const auto q = f.orientation;
  const auto dyn = bodies.dynamic;
  const auto index = bodies.floe_index;
  parallelFor("icetank::solver::split_impulse_positions", bodies.floes, [=](Index k) {
    if (!dyn(k)) return;
    const std::uint32_t i = index(k);
    store3(x, i, load3(x, i) + dt_s * load3(pv, k));
    storeQuat(q, i, rotate(loadQuat(q, i), load3(pw, k), dt_s));
  });
  for (std::int64_t j = 0; j < bodies.rigid; ++j) {
    const std::int64_t i = bodies.floes + j;
    if (!bodies.dynamic(i)) continue;
    RigidBody& b = world.bodies[static_cast<std::size_t>(j)];
    b.position_m += dt_s * load3(pv, i);
    b.orientation = rotate(b.orientation, load3(pw, i), dt_s);
  }
}

}  // namespace solver_detail

void ContactSolver::correctPositions(World& world, const ContactBuffers& contacts, const SolverSettings& settings,
                                     double dt_s) {
  correctPositions(world, contacts, {}, settings, dt_s);
}

void ContactSolver::correctPositions(World& world, const ContactBuffers& contacts,
                                     const std::vector<PrismaticJoint>& joints, const SolverSettings& settings,
                                     double dt_s) {
  if (prepared_for_ != &contacts || prepared_count_ != contacts.size() || joint_rows_.size() != joints.size()) {
    // No velocity solve on these contacts: build the rows on a shallow copy whose tangent columns are private
    // (the correction uses normal rows only, so any tangent basis will do).
    ContactBuffers shadow = contacts;
    shadow.tangent1 = Vec3Buffer("solver.shadow.tangent1", static_cast<std::size_t>(contacts.size()));
    shadow.tangent2 = Vec3Buffer("solver.shadow.tangent2", static_cast<std::size_t>(contacts.size()));
    prepare(world, shadow, joints, settings, dt_s);
  }
  prepared_for_ = nullptr;
  prepared_count_ = -1;

  const std::int64_t nb = bodies_.size();
  if (static_cast<std::int64_t>(pseudo_v_.extent(0)) < nb) {
    Kokkos::resize(pseudo_v_, static_cast<std::size_t>(nb + nb / 2 + 16));
    Kokkos::resize(pseudo_w_, static_cast<std::size_t>(nb + nb / 2 + 16));
  }
  const auto pv = pseudo_v_, pw = pseudo_w_;
  parallelFor("icetank::solver::split_impulse_clear", nb, [=](Index i) {
    for (int c = 0; c < 3; ++c) pv(i, c) = pw(i, c) = 0;
  });

  // Per contact: target pseudo normal velocity beta/dt * depth, or -1 where the correction is disabled.
  const auto target = rows_.split_target_mps, pseudo = rows_.pseudo_impulse_Ns;
  const auto depth = contacts.depth_m, pn = contacts.impulse_normal_Ns, lim = contacts.impulse_limit_Ns;
  const auto enabled = contacts.position_correction;
  const double beta0 = settings.split_impulse_beta0;
  parallelFor("icetank::solver::split_impulse_targets", contacts.size(), [=](Index i) {
    pseudo(i) = 0;
    if (!enabled(i)) {
      target(i) = -1;
      return;
    }
    const double d = depth(i) > 0 ? depth(i) : 0.0;
    target(i) = splitImpulseBeta(beta0, pn(i), lim(i)) / dt_s * d;
  });

  const SweepViews views(rows_, contacts, bodies_, pv, pw);
  const SplitImpulseKernel kernel{views, target, pseudo};
  const int iterations = settings.split_iterations;
  std::vector<Vector5> joint_pseudo(joint_rows_.size(), Vector5::Zero());
  for (int it = 0; it < iterations; ++it) {
    sweep(kernel);
    // The joint keeps the vessel's locked DOF still under the pseudo impulses too.
    for (std::size_t j = 0; j < joint_rows_.size(); ++j) solveJointRows(joint_rows_[j], bodies_, pv, pw, joint_pseudo[j]);
    if (bodies_.copies > 0) bodies_.averageCopies(vessel_index_, pv, pw);
  }
  applyPseudoVelocities(world, bodies_, pv, pw, dt_s);
  projectPrismaticJoints(world, joints);
}

}  // namespace icetank
