// The vessel-control building blocks: DP controller on a model plant, mooring spread stiffness, catenary.
#include <catch2/catch.hpp>

#include "scenarios/vessel_control/dp_controller.hpp"
#include "scenarios/vessel_control/mooring.hpp"

#include <cmath>

using namespace icetank;

namespace {
// Planar rigid body with linear damping: the plant the DP gains are tuned for.
struct Plant {
  double m = 1e6, Iz = 1e9, d_lin = 2e4, d_rot = 2e7;
  Eigen::Vector3d x = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();   // x, y, heading and rates
  void step(const ThrustCommand& c, const Eigen::Vector2d& disturbance_N, double dt) {
    const double h = x.z();
    const Eigen::Vector2d f(std::cos(h) * c.surge_N - std::sin(h) * c.sway_N + disturbance_N.x(),
                            std::sin(h) * c.surge_N + std::cos(h) * c.sway_N + disturbance_N.y());
    v.x() += dt * (f.x() - d_lin * v.x()) / m;
    v.y() += dt * (f.y() - d_lin * v.y()) / m;
    v.z() += dt * (c.yaw_Nm - d_rot * v.z()) / Iz;
    x += dt * v;
  }
  VesselMeasurement measure(double t) const {
    VesselMeasurement mm;
    mm.time_s = t;
    mm.position_m = {x.x(), x.y(), 0};
    mm.rpy_rad = {0, 0, x.z()};
    mm.velocity_mps = {v.x(), v.y(), 0};
    mm.angular_velocity_radps = {0, 0, v.z()};
    return mm;
  }
};

DpSpec tunedSpec() {
  // Pole placement for m = 1e6 kg: natural frequency 0.1 rad/s, damping ~0.9.
  DpSpec s;
  s.kp = {1e4, 1e4, 1e7};
  s.kd = {1.6e5, 1.6e5, 1.6e8};
  s.ki = {2e2, 2e2, 2e5};
  s.max_thrust = {1e6, 1e6, 1e9};
  s.reference_filter_period_s = 60;
  return s;
}
}  // namespace

TEST_CASE("the DP controller holds position and heading against a constant force", "[scenarios][dp]") {
  Plant p;
  DpController dp(tunedSpec());
  const Eigen::Vector2d push(5e4, -3e4);   // a current load
  const double dt = 0.1;
  for (int k = 0; k < 20000; ++k) p.step(dp.update(p.measure(k * dt), dt), push, dt);
  // Integral action removes the steady error: the oracle is the set-point itself.
  CHECK(std::abs(p.x.x()) < 1e-3);
  CHECK(std::abs(p.x.y()) < 1e-3);
  CHECK(std::abs(p.x.z()) < 1e-5);
}

TEST_CASE("the DP controller follows a set-point step without overshoot above 20 %", "[scenarios][dp]") {
  Plant p;
  DpSpec spec = tunedSpec();
  DpController dp(spec);
  const double dt = 0.1;
  dp.setSetpoint({10.0, 0.0, 0.2});
  double max_x = 0, max_h = 0;
  for (int k = 0; k < 12000; ++k) {
    p.step(dp.update(p.measure(k * dt), dt), Eigen::Vector2d::Zero(), dt);
    max_x = std::max(max_x, p.x.x());
    max_h = std::max(max_h, p.x.z());
  }
  CHECK(p.x.x() == Approx(10.0).margin(1e-2));
  CHECK(p.x.z() == Approx(0.2).margin(1e-3));
  CHECK(max_x < 12.0);
  CHECK(max_h < 0.24);
}

TEST_CASE("thrust limits are respected per degree of freedom", "[scenarios][dp]") {
  DpSpec s = tunedSpec();
  s.max_thrust = {1e3, 2e3, 3e3};
  DpController dp(s);
  VesselMeasurement m;
  m.position_m = {-1000, 500, 0};
  dp.update(m, 0.1);
  dp.setSetpoint({0, 0, 1.0});
  for (int k = 0; k < 100; ++k) {
    const ThrustCommand c = dp.update(m, 0.1);
    CHECK(std::abs(c.surge_N) <= 1e3);
    CHECK(std::abs(c.sway_N) <= 2e3);
    CHECK(std::abs(c.yaw_Nm) <= 3e3);
  }
}

TEST_CASE("a symmetric spread of linear springs has the analytic horizontal stiffness", "[scenarios][mooring]") {
  // Four horizontal lines at 45 degrees: K = sum k d d^T + T/L (I - d d^T) = (2k + 2T/L) I.
  const double k = 1e5, T = 2e4, L = 100;
  std::vector<MooringLine> lines;
  for (int i = 0; i < 4; ++i) {
    const double a = M_PI / 4 + i * M_PI / 2;
    MooringLine l;
    l.anchor_m = {L * std::cos(a), L * std::sin(a), 0};
    l.stiffness_Npm = k;
    l.pretension_N = T;
    lines.push_back(l);
  }
  MooringSpread spread(lines, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  const MooringLoad at_rest = spread.load(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  CHECK(at_rest.force_N.norm() < 1e-6);
  const Eigen::Matrix2d K = spread.horizontalStiffness(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  CHECK(K(0, 0) == Approx(2 * k + 2 * T / L).epsilon(1e-6));
  CHECK(K(1, 1) == Approx(2 * k + 2 * T / L).epsilon(1e-6));
  CHECK(std::abs(K(0, 1)) < 1e-3);
  // Static offset under a small constant force: x = K^-1 F.
  const Eigen::Vector2d F(1e3, 0);
  const Eigen::Vector2d x = K.inverse() * F;
  const MooringLoad off = spread.load({x.x(), x.y(), 0}, Eigen::Quaterniond::Identity());
  CHECK(off.force_N.x() == Approx(-F.x()).epsilon(1e-4));
}

TEST_CASE("the catenary tension inverts the catenary span", "[scenarios][mooring]") {
  const double w = 500, L = 300, h = 50;
  for (double a : {50.0, 200.0, 600.0}) {
    const double suspended = std::sqrt(h * h + 2 * h * a);
    const double X = (L - suspended) + a * std::acosh(1 + h / a);
    CHECK(catenaryHorizontalTension(w, L, X, h) == Approx(w * a).epsilon(1e-9));
  }
  CHECK(catenaryHorizontalTension(w, L, L - h - 1, h) == 0.0);   // slack line
}
