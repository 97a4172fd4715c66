#include "kernels/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>

namespace icetank {

double signedArea(const Polygon2& p) {
  const std::size_t n = p.size();
  double a = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % n];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

Eigen::Vector2d centroid(const Polygon2& p) {
  // Shift to the first vertex first: keeps the formula accurate for polygons far from the origin.
  const std::size_t n = p.size();
  const Eigen::Vector2d o = p[0];
  double a = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d u = p[i] - o;
    const Eigen::Vector2d v = p[(i + 1) % n] - o;
    const double c = u.x() * v.y() - v.x() * u.y();
    a += c;
    cx += (u.x() + v.x()) * c;
    cy += (u.y() + v.y()) * c;
  }
  if (a == 0.0) return o;
  return o + Eigen::Vector2d(cx / (3.0 * a), cy / (3.0 * a));
}

SecondMoments secondMomentsAboutCentroid(const Polygon2& p) {
  const Eigen::Vector2d c = centroid(p);
  const std::size_t n = p.size();
  double ixx = 0, iyy = 0, ixy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d u = p[i] - c;
    const Eigen::Vector2d v = p[(i + 1) % n] - c;
    const double cr = u.x() * v.y() - v.x() * u.y();
    ixx += (u.y() * u.y() + u.y() * v.y() + v.y() * v.y()) * cr;
    iyy += (u.x() * u.x() + u.x() * v.x() + v.x() * v.x()) * cr;
    ixy += (u.x() * v.y() + 2 * u.x() * u.y() + 2 * v.x() * v.y() + v.x() * u.y()) * cr;
  }
  SecondMoments m;
  m.Ixx_m4 = ixx / 12.0;
  m.Iyy_m4 = iyy / 12.0;
  m.Ixy_m4 = ixy / 24.0;
  if (signedArea(p) < 0) {
    m.Ixx_m4 = -m.Ixx_m4;
    m.Iyy_m4 = -m.Iyy_m4;
    m.Ixy_m4 = -m.Ixy_m4;
  }
  return m;
}

PrismMassProperties prismMassProperties(const Polygon2& poly, double h, double rho) {
  PrismMassProperties r;
  r.area_m2 = std::abs(signedArea(poly));
  r.centroid_m = centroid(poly);
  r.mass_kg = rho * r.area_m2 * h;
  const SecondMoments s = secondMomentsAboutCentroid(poly);
  // Waterplane tensor J = [[Iyy, -Ixy], [-Ixy, Ixx]] in (x, y) for the polar moments; principal angle of the
  // area tensor [[Ixx, Ixy],[Ixy, Iyy]] (Mohr's circle).
  const double theta = 0.5 * std::atan2(2.0 * s.Ixy_m4, s.Iyy_m4 - s.Ixx_m4);
  const double c = std::cos(theta), sn = std::sin(theta);
  // Second moments in the rotated frame (x' along theta).
  const double ixx_p = s.Ixx_m4 * c * c + s.Iyy_m4 * sn * sn - 2 * s.Ixy_m4 * sn * c;   // ∫y'² dA
  const double iyy_p = s.Ixx_m4 * sn * sn + s.Iyy_m4 * c * c + 2 * s.Ixy_m4 * sn * c;   // ∫x'² dA
  const double rho_h = rho * h;
  const double thick = r.mass_kg * h * h / 12.0;   // ∫z² dm of the slab
  r.principal_inertia_kgm2 = Eigen::Vector3d(rho_h * ixx_p + thick, rho_h * iyy_p + thick, rho_h * (ixx_p + iyy_p));
  r.principal_angle_rad = theta;
  return r;
}

bool isCounterClockwise(const Polygon2& p) { return signedArea(p) > 0; }

bool isConvex(const Polygon2& p) {
  const std::size_t n = p.size();
  if (n < 3) return false;
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = p[(i + 1) % n] - p[i];
    const Eigen::Vector2d b = p[(i + 2) % n] - p[(i + 1) % n];
    const double cr = a.x() * b.y() - a.y() * b.x();
    const double scale = a.norm() * b.norm();
    if (std::abs(cr) <= 1e-12 * scale) continue;   // collinear
    const int s = cr > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    else if (s != sign) return false;
  }
  return sign != 0;
}

double maxRadius(const Polygon2& p, const Eigen::Vector2d& about) {
  double r2 = 0;
  for (const auto& v : p) r2 = std::max(r2, (v - about).squaredNorm());
  return std::sqrt(r2);
}

}  // namespace icetank
