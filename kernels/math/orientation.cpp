#include "kernels/math/orientation.hpp"

#include <cmath>

namespace icetank {

Eigen::Quaterniond quaternionFromMatrix(const Eigen::Matrix3d& R) {
  double x, y, z, w;
  const double T = R(0, 0) + R(1, 1) + R(2, 2);
  if (T > 0) {
    const double S = 2.0 * std::sqrt(T + 1.0);
    w = S / 4.0;
    x = (R(2, 1) - R(1, 2)) / S;
    y = (R(0, 2) - R(2, 0)) / S;
    z = (R(1, 0) - R(0, 1)) / S;
  } else if (R(0, 0) > R(1, 1) && R(0, 0) > R(2, 2)) {
    const double S = 2.0 * std::sqrt(1.0 + R(0, 0) - R(1, 1) - R(2, 2));
    x = S / 4.0;
    y = (R(0, 1) + R(1, 0)) / S;
    z = (R(2, 0) + R(0, 2)) / S;
    w = (R(2, 1) - R(1, 2)) / S;
  } else if (R(1, 1) > R(2, 2)) {
    const double S = 2.0 * std::sqrt(1.0 + R(1, 1) - R(0, 0) - R(2, 2));
    x = (R(0, 1) + R(1, 0)) / S;
    y = S / 4.0;
    z = (R(1, 2) + R(2, 1)) / S;
    w = (R(0, 2) - R(2, 0)) / S;
  } else {
    const double S = 2.0 * std::sqrt(1.0 + R(2, 2) - R(0, 0) - R(1, 1));
    x = (R(0, 2) + R(2, 0)) / S;
    y = (R(1, 2) + R(2, 1)) / S;
    z = S / 4.0;
    w = (R(1, 0) - R(0, 1)) / S;
  }
  Eigen::Quaterniond q(w, x, y, z);
  q.normalize();   // "Ensure: Q is normalized"
  return q;
}

Eigen::Quaterniond quaternionFromCardan(double r, double p, double y) {
  const double cr = std::cos(0.5 * r), sr = std::sin(0.5 * r);
  const double cp = std::cos(0.5 * p), sp = std::sin(0.5 * p);
  const double cy = std::cos(0.5 * y), sy = std::sin(0.5 * y);
  return Eigen::Quaterniond(cr * cp * cy + sr * sp * sy,   // w
                            sr * cp * cy - cr * sp * sy,   // x
                            cr * sp * cy + sr * cp * sy,   // y
                            cr * cp * sy - sr * sp * cy);  // z
}

Eigen::Quaterniond composeQuaternions(const Eigen::Quaterniond& Q2, const Eigen::Quaterniond& Q1) {
  // Written out as in Sec. 4.1 rather than Q2 * Q1 so the test can pin the two against each other.
  return Eigen::Quaterniond(Q1.w() * Q2.w() - Q1.x() * Q2.x() - Q1.y() * Q2.y() - Q1.z() * Q2.z(),
                            Q1.w() * Q2.x() + Q1.x() * Q2.w() + Q1.y() * Q2.z() - Q1.z() * Q2.y(),
                            Q1.w() * Q2.y() + Q1.y() * Q2.w() + Q1.z() * Q2.x() - Q1.x() * Q2.z(),
                            Q1.w() * Q2.z() + Q1.z() * Q2.w() + Q1.x() * Q2.y() - Q1.y() * Q2.x());
}

Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond& q) {
  const double x = q.x(), y = q.y(), z = q.z(), w = q.w();
  const double yaw = std::atan2(2.0 * (x * y + w * z), w * w + x * x - y * y - z * z);
  double s = 2.0 * (w * y - x * z);
  s = s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s);
  const double pitch = std::asin(s);
  const double roll = std::atan2(2.0 * (y * z + w * x), w * w - x * x - y * y + z * z);
  return {roll, pitch, yaw};
}

Eigen::Vector3d rollPitchYawRates(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega_world) {
  const Eigen::Vector3d rpy = rollPitchYaw(q);
  const double cp = std::cos(rpy.y());
  if (std::abs(cp) < 1e-12) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d w = q.conjugate() * omega_world;   // body-frame angular velocity
  const double sr = std::sin(rpy.x()), cr = std::cos(rpy.x()), sp = std::sin(rpy.y());
  const double roll_rate = w.x() + w.y() * sr * sp / cp + w.z() * cr * sp / cp;
  const double pitch_rate = w.y() * cr - w.z() * sr;
  const double yaw_rate = w.y() * sr / cp + w.z() * cr / cp;
  return {roll_rate, pitch_rate, yaw_rate};
}

}  // namespace icetank
