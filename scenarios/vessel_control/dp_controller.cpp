#include "scenarios/vessel_control/dp_controller.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace icetank {

double wrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0) a += 2.0 * M_PI;
  return a - M_PI;
}

DpController::DpController(const DpSpec& spec) : spec_(spec) {}

ThrustCommand DpController::update(const VesselMeasurement& m, double dt) {
  const double heading = m.rpy_rad.z();
  if (!started_) {
    // The reference starts where the vessel is, so a distant set-point is approached smoothly.
    ref_ = Eigen::Vector3d(m.position_m.x(), m.position_m.y(), heading);
    started_ = true;
  }
  // Critically damped second-order reference model: r'' = w^2 (s - r) - 2 w r'.
  const double w = 2.0 * M_PI / std::max(spec_.reference_filter_period_s, 1e-6);
  Eigen::Vector3d target = spec_.setpoint;
  target.z() = ref_.z() + wrapAngle(target.z() - ref_.z());
  const Eigen::Vector3d acc = w * w * (target - ref_) - 2.0 * w * ref_rate_;
  ref_rate_ += dt * acc;
  ref_ += dt * ref_rate_;

  // Errors in the vessel frame (surge along the heading, sway to port).
  const double c = std::cos(heading), s = std::sin(heading);
  const Eigen::Vector2d e_world(ref_.x() - m.position_m.x(), ref_.y() - m.position_m.y());
  const Eigen::Vector2d v_world(ref_rate_.x() - m.velocity_mps.x(), ref_rate_.y() - m.velocity_mps.y());
  const Eigen::Vector3d err(c * e_world.x() + s * e_world.y(), -s * e_world.x() + c * e_world.y(),
                            wrapAngle(ref_.z() - heading));
  const Eigen::Vector3d derr(c * v_world.x() + s * v_world.y(), -s * v_world.x() + c * v_world.y(),
                             ref_rate_.z() - m.angular_velocity_radps.z());

  Eigen::Vector3d u = spec_.kp.cwiseProduct(err) + spec_.ki.cwiseProduct(integral_) + spec_.kd.cwiseProduct(derr);
  for (int k = 0; k < 3; ++k) {
    const double lim = spec_.max_thrust[k];
    const bool saturated = std::abs(u[k]) >= lim;
    u[k] = std::clamp(u[k], -lim, lim);
    // Anti-windup: integrate only while the actuator can still follow.
    if (!saturated || err[k] * u[k] < 0) integral_[k] += dt * err[k];
  }
  return {u.x(), u.y(), u.z()};
}

namespace {
std::array<double, 3> plain(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eigen(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
}  // namespace

bool DpController::saveState(StateWriter& out) const {
  out.section("dp_controller");
  out.put(static_cast<std::uint8_t>(started_ ? 1 : 0));
  for (const Eigen::Vector3d* v : {&spec_.setpoint, &ref_, &ref_rate_, &integral_}) out.put(plain(*v));
  return true;
}

void DpController::loadState(StateReader& in) {
  in.section("dp_controller");
  started_ = in.get<std::uint8_t>() != 0;
  for (Eigen::Vector3d* v : {&spec_.setpoint, &ref_, &ref_rate_, &integral_}) *v = eigen(in.get<std::array<double, 3>>());
}

}  // namespace icetank
