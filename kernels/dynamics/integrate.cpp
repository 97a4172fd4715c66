#include "kernels/dynamics/integrate.hpp"

#include "kernels/buffer.hpp"
#include "kernels/parallel.hpp"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

namespace icetank {

namespace {
ICETANK_KERNEL Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

// World-frame angular velocity after one step: implicit gyroscopic term where all three moments are finite,
// else (an axis locked by a zero inverse moment) the plain explicit update about the free axes.
ICETANK_KERNEL Eigen::Vector3d angularUpdate(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega_world,
                              const Eigen::Vector3d& torque_world, const Eigen::Vector3d& inv_inertia_body, double dt) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d w_body = R.transpose() * omega_world;
  const Eigen::Vector3d tau_body = R.transpose() * torque_world;
  if (inv_inertia_body.minCoeff() > 0.0) {
    const Eigen::Vector3d I = inv_inertia_body.cwiseInverse();
    return R * implicitGyroscopicStep(I, w_body, tau_body, dt);
  }
  return R * (w_body + dt * inv_inertia_body.cwiseProduct(tau_body));
}
}  // namespace

ICETANK_KERNEL Eigen::Vector3d implicitGyroscopicStep(const Eigen::Vector3d& I, const Eigen::Vector3d& w1, const Eigen::Vector3d& tau,
                                       double dt) {
  // f(w) = I (w - w1) + dt w x (I w) - dt tau; Newton from w1: w2 = w1 - J(w1)^-1 f(w1), with the Jacobian
  // J(w) = I + dt (skew(w) I - skew(I w)).
  const Eigen::Vector3d Iw = I.cwiseProduct(w1);
  const Eigen::Vector3d f = dt * (w1.cross(Iw) - tau);
  const Eigen::Matrix3d J = Eigen::Matrix3d(I.asDiagonal()) + dt * (skew(w1) * I.asDiagonal() - skew(Iw));
  // J x = f by the adjugate (x = (r1 x r2, r2 x r0, r0 x r1) f / det, r_k the rows of J): a few dozen flops
  // where a pivoted LU costs several times more, and J = I + O(dt |w|) is far from singular at any step
  // the integrator is stable for. A badly conditioned J (a body spinning at |w| dt ~ 1) takes the LU.
  const Eigen::Vector3d r0 = J.row(0).transpose(), r1 = J.row(1).transpose(), r2 = J.row(2).transpose();
  const Eigen::Vector3d c0 = r1.cross(r2), c1 = r2.cross(r0), c2 = r0.cross(r1);
  const double det = r0.dot(c0);
  const double scale = r0.norm() * r1.norm() * r2.norm();
  if (!(std::abs(det) > 1e-6 * scale)) return w1 - J.partialPivLu().solve(f);
  return w1 - (c0 * f.x() + c1 * f.y() + c2 * f.z()) / det;
}

ICETANK_KERNEL Eigen::Quaterniond advanceOrientation(const Eigen::Quaterniond& q, const Eigen::Vector3d& w, double dt) {
  const Eigen::Quaterniond spin(0.0, w.x(), w.y(), w.z());
  const Eigen::Quaterniond dq = spin * q;   // q_dot = 1/2 (0, w) q for a body -> world q and world-frame w
  Eigen::Quaterniond out;
  out.coeffs() = q.coeffs() + (0.5 * dt) * dq.coeffs();
  out.normalize();
  return out;
}

void integrateFloeVelocities(FloeBuffers& floes, double dt) {
  const auto vel = floes.velocity_mps, omega = floes.angular_velocity_radps;
  const auto ori = floes.orientation;
  const auto inv_m = floes.inv_mass_perkg;
  const auto inv_I = floes.inv_inertia_body_perkgm2;
  const auto force = floes.force_N, torque = floes.torque_Nm;
  parallelFor("icetank::integrate::floe_velocities", floes.size(), [=](Index i) {
    const double im = inv_m(i);
    if (!(im > 0.0)) return;   // inv_mass = 0: kinematic, keeps its velocity
    for (int c = 0; c < 3; ++c) vel(i, c) += dt * im * force(i, c);
    store3(omega, i, angularUpdate(loadQuat(ori, i), load3(omega, i), load3(torque, i), load3(inv_I, i), dt));
  });
}

void integrateFloePositions(FloeBuffers& floes, double dt) {
  const auto pos = floes.position_m, vel = floes.velocity_mps, omega = floes.angular_velocity_radps;
  const auto ori = floes.orientation;
  parallelFor("icetank::integrate::floe_positions", floes.size(), [=](Index i) {
    for (int c = 0; c < 3; ++c) pos(i, c) += dt * vel(i, c);
    storeQuat(ori, i, advanceOrientation(loadQuat(ori, i), load3(omega, i), dt));
  });
}

void integrateBodyVelocity(RigidBody& b, double dt) {
  if (!b.isDynamic()) return;
  b.velocity_mps += dt * b.inv_mass_perkg * b.force_N;
  b.angular_velocity_radps = angularUpdate(b.orientation, b.angular_velocity_radps, b.torque_Nm,
                                           b.inv_inertia_body_perkgm2, dt);
}

void integrateBodyPosition(RigidBody& b, double dt) {
  if (b.motion == MotionType::Static) return;
  b.position_m += dt * b.velocity_mps;
  b.orientation = advanceOrientation(b.orientation, b.angular_velocity_radps, dt);
}

void integrateVelocities(World& world, double dt) {
  integrateFloeVelocities(world.floes, dt);
  for (RigidBody& b : world.bodies) integrateBodyVelocity(b, dt);
}

void integratePositions(World& world, double dt) {
  integrateFloePositions(world.floes, dt);
  for (RigidBody& b : world.bodies) integrateBodyPosition(b, dt);
}

double floeEquilibriumCenterZ(double h, double rho_i, double rho_w) {
  if (!(rho_i > 0.0 && rho_w > rho_i && h > 0.0))
    throw std::invalid_argument("floeEquilibriumCenterZ: needs thickness > 0 and 0 < rho_ice < rho_water");
  return 0.5 * h - h * rho_i / rho_w;
}

}  // namespace icetank
