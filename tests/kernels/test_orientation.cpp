// Pins the orientation conventions of Metrikin (2014) Sec. 4.1 and 6.1 (kernels/math/orientation.hpp).
#include <catch2/catch.hpp>

#include "kernels/math/orientation.hpp"

#include <cmath>

using namespace icetank;

namespace {
double quatDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // q and -q are the same rotation.
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}
Eigen::Matrix3d cardanMatrix(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}
}  // namespace

TEST_CASE("Alg. 1 recovers the quaternion of a rotation matrix in all four branches", "[kernels][orientation]") {
  // Each rotation steers Alg. 1 into one branch: trace > 0, then R11, R22, R33 largest.
  const Eigen::Quaterniond cases[] = {
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized())),   // T > 0
      Eigen::Quaterniond(Eigen::AngleAxisd(3.0, Eigen::Vector3d(1, 0.1, 0.2).normalized())),  // R11 largest
      Eigen::Quaterniond(Eigen::AngleAxisd(3.0, Eigen::Vector3d(0.1, 1, 0.2).normalized())),  // R22 largest
      Eigen::Quaterniond(Eigen::AngleAxisd(3.0, Eigen::Vector3d(0.1, 0.2, 1).normalized())),  // R33 largest
  };
  for (const auto& q : cases) {
    const Eigen::Matrix3d R = q.toRotationMatrix();
    const Eigen::Quaterniond back = quaternionFromMatrix(R);
    CHECK(quatDistance(back, q) < 1e-14);
    CHECK(std::abs(back.norm() - 1.0) < 1e-15);
    CHECK((back.toRotationMatrix() - R).norm() < 1e-14);
  }
}

TEST_CASE("Cardan angles give the yaw-pitch-roll rotation and round-trip through the Sec. 6.1 formulas",
          "[kernels][orientation]") {
  for (double r : {-2.5, -0.4, 0.0, 0.7, 3.0})
    for (double p : {-1.4, -0.2, 0.0, 0.5, 1.3})
      for (double y : {-3.0, -1.0, 0.0, 0.9, 2.8}) {
        const Eigen::Quaterniond q = quaternionFromCardan(r, p, y);
        CHECK((q.toRotationMatrix() - cardanMatrix(r, p, y)).norm() < 1e-14);
        const Eigen::Vector3d rpy = rollPitchYaw(q);
        CHECK(rpy.x() == Approx(r).margin(1e-12));
        CHECK(rpy.y() == Approx(p).margin(1e-12));
        CHECK(rpy.z() == Approx(y).margin(1e-12));
      }
}

TEST_CASE("the paper's printed composition Q2 Q1 is the Hamilton product Q1 * Q2", "[kernels][orientation]") {
  const Eigen::Quaterniond a = quaternionFromCardan(0.1, -0.3, 1.2), b = quaternionFromCardan(-0.7, 0.2, 0.4);
  CHECK(quatDistance(composeQuaternions(a, b), b * a) < 1e-15);
}

TEST_CASE("roll-pitch-yaw rates invert the Euler-rate kinematics, and are zero at gimbal lock",
          "[kernels][orientation]") {
  const double r = 0.3, p = -0.4, y = 1.1;
  const double rd = 0.05, pd = -0.02, yd = 0.1;
  // Oracle: finite difference of the Cardan rotation gives the angular velocity of these rates.
  const double h = 1e-6;
  const Eigen::Matrix3d R0 = cardanMatrix(r - rd * h, p - pd * h, y - yd * h);
  const Eigen::Matrix3d R1 = cardanMatrix(r + rd * h, p + pd * h, y + yd * h);
  const Eigen::Matrix3d W = (R1 - R0) / (2 * h) * cardanMatrix(r, p, y).transpose();   // skew(omega)
  const Eigen::Vector3d omega(W(2, 1), W(0, 2), W(1, 0));
  const Eigen::Vector3d rates = rollPitchYawRates(quaternionFromCardan(r, p, y), omega);
  CHECK(rates.x() == Approx(rd).margin(1e-8));
  CHECK(rates.y() == Approx(pd).margin(1e-8));
  CHECK(rates.z() == Approx(yd).margin(1e-8));
  const Eigen::Vector3d locked = rollPitchYawRates(quaternionFromCardan(0.2, M_PI / 2, 0.1), {0.1, 0.2, 0.3});
  CHECK(locked.isZero());
}
