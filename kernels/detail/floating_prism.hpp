#pragma once
// Closed-form submerged sums of a floating prism (a floe), the fast path of the fluid loads.
//
// Why: a floe at rest or drifting lies nearly level and its water plane crosses every vertical edge of the
// prism, between the bottom and the top face. Then the submerged solid is the column over the outline P from
// the bottom face z = -h/2 up to the water surface, whose height above the bottom is linear in (x, y):
//
//   d(x, y) = a + b x + c y,   a = h/2 - z0/u_z,  b = -u_x/u_z,  c = -u_y/u_z
//
// (body frame; u = world +z in body coordinates, z0 = world height of the body origin). Every sum the face
// clipping of kernels/detail/submerged_faces.hpp produces is then a polynomial integral over P, and those
// follow from the outline's area moments (Green's theorem, one pass over the edges):
//
//   V    = ∫ d           = a A + b Sx + c Sy
//   M_x  = ∫ x d         = a Sx + b Ixx + c Ixy        M_y = a Sy + b Ixy + c Iyy
//   M_z  = ∫ (d²/2 - (h/2) d)  (the column's first moment in z, from -h/2 to d - h/2)
//   A_sub  = A (bottom) + Σ_edges |e| (d_a + d_b)/2 (the sides are trapezoids)
//   A_proj = max(0, -f_z) A + Σ_edges max(0, f·n_e) |e| (d_a + d_b)/2
//
// Exact (to round-off) whenever 0 <= d <= h at every outline vertex: d is linear, so its extremes over P are
// at vertices, for concave outlines too. The fully submerged (d >= h) and dry (d <= 0) prisms have their own
// closed forms. Any other pose (the plane cuts the top or bottom face, or the floe is tipped by more than
// 60 degrees) returns false and the caller clips the faces. With the moments at hand the cost is one short
// pass over the edges (depths and frontal area), several times cheaper than the clip (perf/fluid_bench).
#include "kernels/detail/submerged_faces.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace icetank::detail {

// Tilt limit of the fast path: u_z = cos(tilt) must be at least this (60 degrees). Beyond it the floe is
// tumbling and the general clip is used; both are exact, the limit only keeps 1/u_z well conditioned.
constexpr double kFloatingPrismMinUpZ = 0.5;

// The outline's moments the closed form needs: area integrals of 1, x, y, x², y², xy over P, and the
// boundary integrals of 1, x, y (perimeter and first moments of the outline). Floes keep the pose-independent
// ones in FloeBuffers::waterplane_moments (their body frame makes Sx = Sy = Ixy = 0).
struct OutlineMoments {
  double area_m2 = 0, sx_m3 = 0, sy_m3 = 0, ixx_m4 = 0, iyy_m4 = 0, ixy_m4 = 0;
  double perimeter_m = 0, lx_m2 = 0, ly_m2 = 0;   // ∮ ds, ∮ x ds, ∮ y ds
};

// One pass over the edges (Green's theorem; `vertex(k)` CCW).
template <class VertexAt>
ICETANK_KERNEL OutlineMoments outlineMoments(const VertexAt& vertex, int n) {
  double A2 = 0, Sx6 = 0, Sy6 = 0, Ixx12 = 0, Iyy12 = 0, Ixy24 = 0, P = 0, Lx2 = 0, Ly2 = 0;
  Eigen::Vector2d p = vertex(n - 1);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d q = vertex(k);
    const double cross = p.x() * q.y() - q.x() * p.y();
    A2 += cross;
    Sx6 += (p.x() + q.x()) * cross;
    Sy6 += (p.y() + q.y()) * cross;
    Ixx12 += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * cross;
    Iyy12 += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * cross;
    Ixy24 += (p.x() * (2.0 * p.y() + q.y()) + q.x() * (p.y() + 2.0 * q.y())) * cross;
    const double len = (q - p).norm();
    P += len;
    Lx2 += len * (p.x() + q.x());
    Ly2 += len * (p.y() + q.y());
    p = q;
  }
  OutlineMoments m;
  m.area_m2 = 0.5 * A2;
  m.sx_m3 = Sx6 / 6.0;
  m.sy_m3 = Sy6 / 6.0;
  m.ixx_m4 = Ixx12 / 12.0;
  m.iyy_m4 = Iyy12 / 12.0;
  m.ixy_m4 = Ixy24 / 24.0;
  m.perimeter_m = P;
  m.lx_m2 = 0.5 * Lx2;
  m.ly_m2 = 0.5 * Ly2;
  return m;
}

// `vertex(k)`: outline vertex k (body frame, CCW seen from +z); `m`: its moments. `flow_dir`: unit relative
// flow direction in the body frame (zero: no form drag). On success fills `sums` (replacing its content) and
// returns true. What remains per edge is the depth test and the frontal area, which depends on the flow.
template <class VertexAt>
ICETANK_KERNEL bool floatingPrismSums(const VertexAt& vertex, int n, double thickness_m, const OutlineMoments& m,
                       const Eigen::Vector3d& up_body, double com_height_m, const Eigen::Vector3d& flow_dir,
                       SubmergedSums& sums) {
  if (!(up_body.z() >= kFloatingPrismMinUpZ) || n < 3) return false;
  const double h = thickness_m, hz = 0.5 * thickness_m;
  const double inv_uz = 1.0 / up_body.z();
  const double a = hz - com_height_m * inv_uz, b = -up_body.x() * inv_uz, c = -up_body.y() * inv_uz;
  // Frontal area of the sides: with the immersion depth, and for the whole side (fully submerged case).
  double proj_sides_m2 = 0, proj_full_m = 0;
  double d_min = 1e300, d_max = -1e300;
  Eigen::Vector2d p = vertex(n - 1);
  double dp = a + b * p.x() + c * p.y();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d q = vertex(k);
    const double dq = a + b * q.x() + c * q.y();
    d_min = std::min(d_min, dq);
    d_max = std::max(d_max, dq);
    // Outward normal of a CCW edge is (ey, -ex)/|e|: f·n |e| needs no square root. max(0, x) as
    // (x + |x|) / 2, exact in floating point and without a branch (the sign of x is a coin toss per edge).
    const double cos_len = flow_dir.x() * (q.y() - p.y()) - flow_dir.y() * (q.x() - p.x());
    const double facing = 0.5 * (cos_len + std::abs(cos_len));
    proj_sides_m2 += facing * (0.5 * (dp + dq));
    proj_full_m += facing;
    p = q;
    dp = dq;
  }
  sums = SubmergedSums{};
  if (d_max <= 0.0) return true;   // dry
  const double A = m.area_m2;
  if (d_min >= h) {   // fully submerged: the whole prism, centroid of the outline at mid-thickness
    sums.volume_m3 = A * h;
    sums.volume_moment_m4 = Eigen::Vector3d(m.sx_m3 * h, m.sy_m3 * h, 0.0);
    sums.wetted_area_m2 = 2.0 * A + m.perimeter_m * h;
    sums.projected_area_m2 = std::abs(flow_dir.z()) * A + proj_full_m * h;
    return true;
  }
  if (d_min < 0.0 || d_max > h) return false;   // the plane cuts the bottom or the top face: clip
  const double V = a * A + b * m.sx_m3 + c * m.sy_m3;
  const double D2 = a * a * A + 2.0 * a * (b * m.sx_m3 + c * m.sy_m3) + b * b * m.ixx_m4 +
                    2.0 * b * c * m.ixy_m4 + c * c * m.iyy_m4;
  sums.volume_m3 = V;
  sums.volume_moment_m4 = Eigen::Vector3d(a * m.sx_m3 + b * m.ixx_m4 + c * m.ixy_m4,
                                          a * m.sy_m3 + b * m.ixy_m4 + c * m.iyy_m4, 0.5 * D2 - hz * V);
  // Sides are trapezoids: sum |e| (d_a + d_b) / 2 = a P + b ∮x ds + c ∮y ds, as d is linear.
  sums.wetted_area_m2 = A + a * m.perimeter_m + b * m.lx_m2 + c * m.ly_m2;
  sums.projected_area_m2 = std::max(0.0, -flow_dir.z()) * A + proj_sides_m2;
  return true;
}

}  // namespace icetank::detail
