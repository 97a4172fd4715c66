#pragma once
// Internals of the fluid loads (kernels/dynamics/fluid_forces.hpp): the part of a planar face that lies below the
// water plane z = 0, and the submerged volume assembled from those parts.
//
// Why faces and not a volume clip: the submerged solid of a closed surface S cut by the plane is bounded by
// S ∩ {z < 0} and by a cap lying in the plane. Take every pyramid from one apex `o` ON the water plane to a
// submerged face part; the cap's pyramids have zero height, so summing the face pyramids alone gives the
// exact submerged volume and first moment (Catto 2006's "tetrahedra to a point on the plane", generalised
// from triangles to planar polygons). A pyramid over a planar base of area A and centroid c has volume
// n·(c - o) A / 3 and its centroid at o + 3/4 (c - o), whatever the base's shape.
//
// Faces may be concave (a floe's top and bottom): the clip below keeps the polygon's vertex order
// (Sutherland-Hodgman against one half-space) and the area integrals use a signed fan from the first
// emitted vertex, so overlapping fan triangles cancel exactly. Everything is plain inline code on Eigen
// fixed-size types: no allocation, no virtual calls, usable inside a parallelFor body.
#include "kernels/kernel.hpp"
#include <Eigen/Core>

#include <cmath>

namespace icetank::detail {

// Streaming area integrals of a planar polygon whose vertices arrive in order (counter-clockwise about
// `normal`). Fan triangles from the first vertex; signed, so concave and self-overlapping clips are exact.
struct PlanarAreaAccumulator {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit outward normal of the face
  Eigen::Vector3d first = Eigen::Vector3d::Zero(), prev = Eigen::Vector3d::Zero();
  int count = 0;
  double twice_area_m2 = 0;                                  // 2 A (signed about `normal`)
  Eigen::Vector3d six_area_moment_m3 = Eigen::Vector3d::Zero();   // 2 A * 3 c: sum of a2 * (p0 + p1 + p2)

  ICETANK_KERNEL void emit(const Eigen::Vector3d& p) {
    if (count == 0) {
      first = p;
    } else if (count >= 2) {
      const double a2 = (prev - first).cross(p - first).dot(normal);
      twice_area_m2 += a2;
      six_area_moment_m3 += a2 * (first + prev + p);
    }
    prev = p;
    ++count;
  }
  ICETANK_KERNEL double area_m2() const { return 0.5 * twice_area_m2; }
  // Area centroid; only meaningful when area_m2() > 0.
  ICETANK_KERNEL Eigen::Vector3d centroid_m() const { return six_area_moment_m3 / (3.0 * twice_area_m2); }
};

// Submerged part of one face, from its vertices p[k] and their heights z[k] above the water (world z).
// Sutherland-Hodgman against the half-space z <= 0: vertex order is kept, so the signed fan stays exact.
template <class PointAt, class HeightAt>
ICETANK_KERNEL inline PlanarAreaAccumulator clipFaceBelowWater(int n_vertices, const Eigen::Vector3d& unit_normal,
                                                const PointAt& point_at, const HeightAt& height_at) {
  PlanarAreaAccumulator acc;
  acc.normal = unit_normal;
  Eigen::Vector3d a = point_at(n_vertices - 1);
  double za = height_at(n_vertices - 1);
  for (int k = 0; k < n_vertices; ++k) {
    const Eigen::Vector3d b = point_at(k);
    const double zb = height_at(k);
    const bool a_in = za <= 0.0, b_in = zb <= 0.0;
    if (a_in != b_in) acc.emit(a + (za / (za - zb)) * (b - a));   // za - zb != 0: the signs differ
    if (b_in) acc.emit(b);
    a = b;
    za = zb;
  }
  return acc;
}

// Running sums over the submerged face parts of one body (body frame), from which the fluid loads follow.
struct SubmergedSums {
  double volume_m3 = 0;                                         // sum of pyramid volumes
  Eigen::Vector3d volume_moment_m4 = Eigen::Vector3d::Zero();   // sum of volume * pyramid centroid
  double wetted_area_m2 = 0;                                    // A_sub of Sec. 5.3.1
  double projected_area_m2 = 0;                                 // sum of max(0, u·n) A: faces that meet the flow

  // Adds one clipped face. apex_m: a point on the water plane (body frame); flow_dir: unit relative flow
  // direction in the body frame (zero vector: no form drag).
  ICETANK_KERNEL void addFace(const PlanarAreaAccumulator& face, const Eigen::Vector3d& apex_m, const Eigen::Vector3d& flow_dir) {
    const double area = face.area_m2();
    if (!(area > 0.0)) return;
    const Eigen::Vector3d c = face.centroid_m();
    const double v = face.normal.dot(c - apex_m) * area / 3.0;
    volume_m3 += v;
    volume_moment_m4 += v * (apex_m + 0.75 * (c - apex_m));
    wetted_area_m2 += area;
    const double cos_flow = flow_dir.dot(face.normal);
    if (cos_flow > 0.0) projected_area_m2 += cos_flow * area;
  }
};

}  // namespace icetank::detail
