#pragma once
// Closed test hulls for the slicing and crushing suites, built here so that each has a known exact section:
// regular n-gon frustums (cylinder, cone), a Wigley hull on a grid, and several boxes in one mesh.
// (scenarios/ builds the production hulls; these are small and their oracles are written next to them.)
#include "kernels/geometry/triangle_mesh.hpp"
#include "kernels/math/constants.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

namespace icetank::test {

// Regular n-gon frustum around the z axis: ring radius r_bot at z_bot, r_top at z_top, first corner at angle
// `phase_rad`, caps closed, outward winding. r_bot == r_top is a polygonal cylinder.
inline TriangleMesh makeFrustumMesh(int n, double r_bot, double r_top, double z_bot, double z_top,
                                    double phase_rad = 0.0, const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  TriangleMesh m;
  for (int ring = 0; ring < 2; ++ring)
    for (int k = 0; k < n; ++k) {
      const double a = phase_rad + 2 * kPi * k / n;
      const double r = ring == 0 ? r_bot : r_top;
      m.vertices_m.push_back(offset + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), ring == 0 ? z_bot : z_top));
    }
  const auto N = static_cast<std::uint32_t>(n);
  const std::uint32_t cb = 2 * N, ct = 2 * N + 1;
  m.vertices_m.push_back(offset + Eigen::Vector3d(0, 0, z_bot));
  m.vertices_m.push_back(offset + Eigen::Vector3d(0, 0, z_top));
  for (std::uint32_t k = 0; k < N; ++k) {
    const std::uint32_t k1 = (k + 1) % N;
    m.triangles.push_back({k, k1, N + k1});
    m.triangles.push_back({k, N + k1, N + k});
    m.triangles.push_back({cb, k1, k});
    m.triangles.push_back({ct, N + k, N + k1});
  }
  if (!m.buildConnectivity()) throw std::logic_error("makeFrustumMesh: non-manifold");
  return m;
}

// Area of the regular n-gon of circumradius r (the exact section of the frustums above).
inline double regularPolygonArea(int n, double r) { return 0.5 * n * r * r * std::sin(2 * kPi / n); }

// Wigley hull y = ±B/2 (1 - (2x/L)^2)(1 - (z/T)^2) on an nx by nz grid for z in [z_bot, z_top] (z_bot > -T
// keeps a flat bottom), bottom and deck closed by strips between the two sides. Rows j = 0..nz are at
// z_j = z_bot + j (z_top - z_bot) / nz.
struct WigleyGrid {
  double L, B, T, z_bot, z_top;
  int nx, nz;
  double x(int i) const { return -0.5 * L + L * i / nx; }
  double z(int j) const { return z_bot + (z_top - z_bot) * j / nz; }
  double y(int i, int j) const {
    const double a = 2 * x(i) / L, c = z(j) / T;
    return 0.5 * B * (1 - a * a) * (1 - c * c);
  }
  // The exact waterline polygon of the mesh at row j (counter-clockwise).
  std::vector<Eigen::Vector2d> rowPolygon(int j) const {
    std::vector<Eigen::Vector2d> p;
    for (int i = 0; i <= nx; ++i) p.emplace_back(x(i), -y(i, j));
    for (int i = nx - 1; i >= 1; --i) p.emplace_back(x(i), y(i, j));
    return p;
  }
};

inline TriangleMesh makeWigleyMesh(const WigleyGrid& g) {
  TriangleMesh m;
  // Vertex index of (i, j, side): the stem columns i = 0 and i = nx are shared by both sides.
  std::vector<std::uint32_t> idx(static_cast<std::size_t>((g.nx + 1) * (g.nz + 1) * 2));
  auto at = [&](int i, int j, int side) -> std::uint32_t& {
    return idx[static_cast<std::size_t>(((j * (g.nx + 1)) + i) * 2 + side)];
  };
  for (int j = 0; j <= g.nz; ++j)
    for (int i = 0; i <= g.nx; ++i)
      for (int side = 0; side < 2; ++side) {
        if (side == 1 && (i == 0 || i == g.nx)) {
          at(i, j, 1) = at(i, j, 0);
          continue;
        }
        at(i, j, side) = static_cast<std::uint32_t>(m.vertices_m.size());
        m.vertices_m.emplace_back(g.x(i), side == 0 ? g.y(i, j) : -g.y(i, j), g.z(j));
      }
  for (int j = 0; j < g.nz; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::uint32_t a = at(i, j, 0), b = at(i + 1, j, 0), c = at(i + 1, j + 1, 0), d = at(i, j + 1, 0);
      m.triangles.push_back({a, c, b});   // starboard (y > 0): outward is +y
      m.triangles.push_back({a, d, c});
      const std::uint32_t pa = at(i, j, 1), pb = at(i + 1, j, 1), pc = at(i + 1, j + 1, 1), pd = at(i, j + 1, 1);
      m.triangles.push_back({pa, pb, pc});  // port (y < 0)
      m.triangles.push_back({pa, pc, pd});
    }
  for (int cap = 0; cap < 2; ++cap) {   // bottom (j = 0, outward -z) and deck (j = nz, outward +z)
    const int j = cap == 0 ? 0 : g.nz;
    for (int i = 0; i < g.nx; ++i) {
      const std::uint32_t s0 = at(i, j, 0), s1 = at(i + 1, j, 0), p0 = at(i, j, 1), p1 = at(i + 1, j, 1);
      if (i + 1 < g.nx) cap == 0 ? m.triangles.push_back({s0, s1, p1}) : m.triangles.push_back({s0, p1, s1});
      if (i > 0) cap == 0 ? m.triangles.push_back({s0, p1, p0}) : m.triangles.push_back({s0, p0, p1});
    }
  }
  if (!m.buildConnectivity()) throw std::logic_error("makeWigleyMesh: non-manifold");
  return m;
}

// Several closed pieces in one TriangleMesh (a hull with thruster boxes), connectivity rebuilt.
inline TriangleMesh mergeMeshes(const std::vector<TriangleMesh>& parts) {
  TriangleMesh m;
  for (const TriangleMesh& p : parts) {
    const auto base = static_cast<std::uint32_t>(m.vertices_m.size());
    m.vertices_m.insert(m.vertices_m.end(), p.vertices_m.begin(), p.vertices_m.end());
    for (const auto& t : p.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  if (!m.buildConnectivity()) throw std::logic_error("mergeMeshes: non-manifold");
  return m;
}

inline double polygonArea(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

}  // namespace icetank::test
