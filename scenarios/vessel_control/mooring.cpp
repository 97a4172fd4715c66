#include "scenarios/vessel_control/mooring.hpp"

#include <algorithm>
#include <cmath>

namespace icetank {

namespace {
// Horizontal span of a catenary touching down tangentially, parameter a = H/w, height h, total length L.
double catenarySpan(double a, double h, double L) {
  const double suspended = std::sqrt(h * h + 2.0 * h * a);
  return (L - suspended) + a * std::acosh(1.0 + h / a);
}
}  // namespace

double catenaryHorizontalTension(double w, double L, double X, double h) {
  if (h <= 0 || w <= 0 || L <= h) return 0.0;
  if (X <= L - h) return 0.0;   // slack: the line hangs vertically with the rest on the sea bed
  const double a_max = (L * L - h * h) / (2.0 * h);   // the whole line is suspended
  const double x_max = catenarySpan(a_max, h, L);
  if (X >= x_max) {
    // Taut beyond the touchdown limit: continue with the tangent stiffness of the last catenary state
    // (an inextensible line would give infinite force; this keeps the solve finite and monotonic).
    const double da = 1e-6 * a_max;
    const double k = w * da / (x_max - catenarySpan(a_max - da, h, L));
    return w * a_max + k * (X - x_max);
  }
  double lo = 1e-9 * a_max, hi = a_max;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (catenarySpan(mid, h, L) < X) lo = mid;
    else hi = mid;
  }
  return w * 0.5 * (lo + hi);
}

MooringSpread::MooringSpread(std::vector<MooringLine> lines, const Eigen::Vector3d& p, const Eigen::Quaterniond& q)
    : lines_(std::move(lines)) {
  for (const MooringLine& l : lines_) {
    const Eigen::Vector3d fairlead = p + q * l.fairlead_body_m;
    const double d = (l.anchor_m - fairlead).norm();
    // Unstretched length such that the spring starts at its pretension.
    rest_length_m_.push_back(l.stiffness_Npm > 0 ? d - l.pretension_N / l.stiffness_Npm : d);
  }
}

MooringLoad MooringSpread::load(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) const {
  MooringLoad out;
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const MooringLine& l = lines_[k];
    const Eigen::Vector3d arm = q * l.fairlead_body_m;
    const Eigen::Vector3d fairlead = p + arm;
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    if (l.model == MooringLine::Model::LinearSpring) {
      const Eigen::Vector3d d = l.anchor_m - fairlead;
      const double len = d.norm();
      if (len > 0) f = std::max(0.0, l.stiffness_Npm * (len - rest_length_m_[k])) * d / len;
    } else {
      const Eigen::Vector2d dh(l.anchor_m.x() - fairlead.x(), l.anchor_m.y() - fairlead.y());
      const double X = dh.norm();
      const double h = fairlead.z() - l.anchor_m.z();
      const double H = catenaryHorizontalTension(l.weight_per_length_Npm, l.length_m, X, h);
      // Vertical pull at the fairlead is the weight of the suspended part: w * sqrt(h^2 + 2 h a).
      const double a = l.weight_per_length_Npm > 0 ? H / l.weight_per_length_Npm : 0;
      const double V = l.weight_per_length_Npm * std::min(l.length_m, std::sqrt(h * h + 2.0 * h * a));
      if (X > 0) f = Eigen::Vector3d(H * dh.x() / X, H * dh.y() / X, -V);
    }
    out.force_N += f;
    out.torque_Nm += arm.cross(f);
  }
  return out;
}

Eigen::Matrix2d MooringSpread::horizontalStiffness(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) const {
  Eigen::Matrix2d K;
  const double h = 1e-3;
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector3d dp = Eigen::Vector3d::Zero();
    dp[j] = h;
    const Eigen::Vector3d fp = load(p + dp, q).force_N, fm = load(p - dp, q).force_N;
    K(0, j) = -(fp.x() - fm.x()) / (2 * h);
    K(1, j) = -(fp.y() - fm.y()) / (2 * h);
  }
  return K;
}

}  // namespace icetank
