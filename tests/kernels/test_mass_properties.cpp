// Mass properties of closed meshes (Metrikin 2014, Sec. 4.1 steps 1-9), against closed-form oracles.
#include <catch2/catch.hpp>

#include "kernels/mass_properties.hpp"
#include "kernels/math/orientation.hpp"
#include "kernels/math/constants.hpp"

#include <cmath>
#include <stdexcept>

using namespace icetank;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinAbs;

namespace {

// Regular N-gon prism of circumradius R and height H, base at z = z0, centred on the z axis (outward winding).
TriangleMesh prismMesh(int n, double radius_m, double height_m, double z0_m) {
  TriangleMesh m;
  for (int level = 0; level < 2; ++level)
    for (int k = 0; k < n; ++k) {
      const double a = 2 * kPi * k / n;
      m.vertices_m.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a), z0_m + level * height_m);
    }
  const auto un = static_cast<std::uint32_t>(n);
  const std::uint32_t cb = 2 * un, ct = 2 * un + 1;
  m.vertices_m.emplace_back(0, 0, z0_m);
  m.vertices_m.emplace_back(0, 0, z0_m + height_m);
  for (std::uint32_t k = 0; k < un; ++k) {
    const std::uint32_t k1 = (k + 1) % un;
    m.triangles.push_back({cb, k1, k});
    m.triangles.push_back({ct, un + k, un + k1});
    m.triangles.push_back({k, k1, un + k1});
    m.triangles.push_back({k, un + k1, un + k});
  }
  return m;
}

// Wigley hull y = +-B/2 (1 - (2x/L)^2)(1 - (z/T)^2), -L/2 <= x <= L/2, -T <= z <= 0, closed by a flat deck
// at z = 0. Vertices on the centre plane (ends and keel) are shared by both sides so the mesh is closed.
struct Wigley {
  double L, B, T;
  int nx, nz;
  double halfBeam(double x, double z) const { return B / 2 * (1 - 4 * x * x / (L * L)) * (1 - z * z / (T * T)); }
  double x(int i) const { return -L / 2 + L * i / nx; }
  double z(int j) const { return -T + T * j / nz; }   // j = 0 keel, j = nz deck
};

TriangleMesh wigleyMesh(const Wigley& w) {
  TriangleMesh m;
  // index[side][i][j]; side 0: +y, side 1: -y (shared where the half beam is zero).
  std::vector<std::vector<std::vector<std::uint32_t>>> index(
      2, std::vector<std::vector<std::uint32_t>>(w.nx + 1, std::vector<std::uint32_t>(w.nz + 1)));
  for (int i = 0; i <= w.nx; ++i)
    for (int j = 0; j <= w.nz; ++j) {
      const bool centre = (i == 0 || i == w.nx || j == 0);
      const double y = centre ? 0.0 : w.halfBeam(w.x(i), w.z(j));
      index[0][i][j] = static_cast<std::uint32_t>(m.vertices_m.size());
      m.vertices_m.emplace_back(w.x(i), y, w.z(j));
      if (centre) {
        index[1][i][j] = index[0][i][j];
      } else {
        index[1][i][j] = static_cast<std::uint32_t>(m.vertices_m.size());
        m.vertices_m.emplace_back(w.x(i), -y, w.z(j));
      }
    }
  for (int i = 0; i < w.nx; ++i)
    for (int j = 0; j < w.nz; ++j) {
      const auto& p = index[0];
      const auto& s = index[1];
      // +y side: outward normal +y; (x, z) counter-clockwise seen from +y is (x+, z-) ...
      m.triangles.push_back({p[i][j], p[i][j + 1], p[i + 1][j + 1]});
      m.triangles.push_back({p[i][j], p[i + 1][j + 1], p[i + 1][j]});
      m.triangles.push_back({s[i][j], s[i + 1][j + 1], s[i][j + 1]});
      m.triangles.push_back({s[i][j], s[i + 1][j], s[i + 1][j + 1]});
    }
  // Deck (normal +z): strips between the two sides at j = nz; the end strips degenerate to one triangle.
  for (int i = 0; i < w.nx; ++i) {
    const std::uint32_t p0 = index[0][i][w.nz], p1 = index[0][i + 1][w.nz];
    const std::uint32_t s0 = index[1][i][w.nz], s1 = index[1][i + 1][w.nz];
    if (p0 != s0) m.triangles.push_back({p0, s0, s1});
    if (p1 != s1) m.triangles.push_back({p0, s1, p1});
  }
  return m;
}

// Exact volume and first z moment of the discretised Wigley mesh computed another way: the hull is the
// graph |y| <= y~(x, z) of the piecewise-linear interpolant on the side triangles, so
// V = 2 sum A_xz mean(y) and Qz = 2 sum A_xz/12 (sum z_i y_i + sum z_i sum y_i), Qx alike. (The quads are
// split along one diagonal, so the discrete hull is not fore-aft symmetric and Qx is not exactly zero.)
void wigleyDiscreteOracle(const TriangleMesh& m, double& volume, double& first_moment_x, double& first_moment_z) {
  volume = 0;
  first_moment_x = 0;
  first_moment_z = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices_m[t[0]];
    const Eigen::Vector3d& b = m.vertices_m[t[1]];
    const Eigen::Vector3d& c = m.vertices_m[t[2]];
    if (a.z() == 0 && b.z() == 0 && c.z() == 0) continue;   // deck
    if (a.y() + b.y() + c.y() <= 0) continue;                // count the +y side once, then double it
    const double area = 0.5 * std::abs((b.x() - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (b.z() - a.z()));
    volume += 2 * area * (a.y() + b.y() + c.y()) / 3;
    first_moment_x += 2 * area / 12 *
                      (a.x() * a.y() + b.x() * b.y() + c.x() * c.y() + (a.x() + b.x() + c.x()) * (a.y() + b.y() + c.y()));
    first_moment_z += 2 * area / 12 *
                      (a.z() * a.y() + b.z() * b.y() + c.z() * c.y() + (a.z() + b.z() + c.z()) * (a.y() + b.y() + c.y()));
  }
}

}  // namespace

TEST_CASE("a box has volume 8 hx hy hz, its centre as centre of mass and inertia m/3 (hy^2 + hz^2) ...",
          "[kernels][mass_properties]") {
  const Eigen::Vector3d c(5, -3, 2), h(3, 2, 0.5);
  const double rho = 900;
  const auto p = computeMassProperties(makeBoxMesh(c, h), rho);
  const double v = 8 * h.x() * h.y() * h.z(), m = rho * v;
  CHECK_THAT(p.volume_m3, WithinRel(v, 1e-12));
  CHECK_THAT(p.mass_kg, WithinRel(m, 1e-12));
  for (int k = 0; k < 3; ++k) CHECK_THAT(p.center_of_mass_m[k], WithinRel(c[k], 1e-12));
  const Eigen::Vector3d expected(m / 3 * (h.y() * h.y() + h.z() * h.z()), m / 3 * (h.x() * h.x() + h.z() * h.z()),
                                 m / 3 * (h.x() * h.x() + h.y() * h.y()));
  for (int k = 0; k < 3; ++k) CHECK_THAT(p.principal_inertia_kgm2[k], WithinRel(expected[k], 1e-12));
  CHECK(std::abs(p.inertia_about_com_kgm2(0, 1)) < 1e-9 * expected.sum());
  CHECK(p.principal_to_mesh.isIdentity(0));   // already diagonal: the mesh axes are kept
}

TEST_CASE("a regular polygonal prism matches the exact prism formulas to 1e-12", "[kernels][mass_properties]") {
  const int n = 24;
  const double r = 1.5, hgt = 2.0, z0 = -1.2, rho = 1000;
  const auto p = computeMassProperties(prismMesh(n, r, hgt, z0), rho);
  // Area of the N-gon and its polar moment from the N isoceles triangles (0, p, q):
  // J = sum A_t (|p|^2 + |q|^2 + p.q) / 6 = A R^2 (2 + cos(2 pi / N)) / 6.
  const double area = 0.5 * n * r * r * std::sin(2 * kPi / n);
  const double polar = area * r * r * (2 + std::cos(2 * kPi / n)) / 6;
  const double m = rho * area * hgt;
  CHECK_THAT(p.volume_m3, WithinRel(area * hgt, 1e-12));
  CHECK_THAT(p.center_of_mass_m.z(), WithinRel(z0 + hgt / 2, 1e-12));
  CHECK_THAT(p.center_of_mass_m.x(), WithinAbs(0, 1e-12));
  CHECK_THAT(p.principal_inertia_kgm2.z(), WithinRel(rho * hgt * polar, 1e-12));
  const double ixx = rho * hgt * polar / 2 + m * hgt * hgt / 12;   // Ixx = Iyy by the N-fold symmetry
  CHECK_THAT(p.principal_inertia_kgm2.x(), WithinRel(ixx, 1e-12));
  CHECK_THAT(p.principal_inertia_kgm2.y(), WithinRel(ixx, 1e-12));
}

TEST_CASE("a Wigley hull mesh has the exact volume and centre of buoyancy of its discretised surface",
          "[kernels][mass_properties]") {
  const Wigley w{10.0, 1.0, 0.625, 40, 16};
  const auto mesh = wigleyMesh(w);
  const auto p = computeMassProperties(mesh, 1.0);
  double v = 0, qx = 0, qz = 0;
  wigleyDiscreteOracle(mesh, v, qx, qz);
  CHECK_THAT(p.volume_m3, WithinRel(v, 1e-12));
  CHECK_THAT(p.center_of_mass_m.z(), WithinRel(qz / v, 1e-12));
  CHECK_THAT(p.center_of_mass_m.x(), WithinAbs(qx / v, 1e-12));
  CHECK_THAT(p.center_of_mass_m.y(), WithinAbs(0, 1e-12));
}

TEST_CASE("the Wigley hull volume converges at second order to 4/9 L B T", "[kernels][mass_properties]") {
  const double L = 10, B = 1, T = 0.625;
  const double exact = 4.0 / 9.0 * L * B * T;
  const double v1 = computeMassProperties(wigleyMesh({L, B, T, 20, 8}), 1.0).volume_m3;
  const double v2 = computeMassProperties(wigleyMesh({L, B, T, 40, 16}), 1.0).volume_m3;
  const double v4 = computeMassProperties(wigleyMesh({L, B, T, 80, 32}), 1.0).volume_m3;
  // Piecewise-linear interpolation: the error quarters when the grid is halved.
  CHECK_THAT((exact - v1) / (exact - v2), WithinRel(4.0, 0.02));
  CHECK_THAT((exact - v2) / (exact - v4), WithinRel(4.0, 0.02));
  const double richardson = (4 * v4 - v2) / 3;
  CHECK_THAT(richardson, WithinRel(exact, 1e-6));
  // Centre of buoyancy of the continuous hull: z = -3T/8.
  const auto p = computeMassProperties(wigleyMesh({L, B, T, 80, 32}), 1.0);
  CHECK_THAT(p.center_of_mass_m.z(), WithinRel(-3 * T / 8, 1e-3));
}

TEST_CASE("a rotated box has the rotation as principal axes and the box moments as principal moments",
          "[kernels][mass_properties]") {
  const Eigen::Vector3d h(3, 2, 1);
  const Eigen::Matrix3d r0 = quaternionFromCardan(0.3, -0.2, 0.5).toRotationMatrix();
  const Eigen::Vector3d shift(10, 4, -2);
  TriangleMesh mesh = makeBoxMesh(Eigen::Vector3d::Zero(), h);
  for (auto& v : mesh.vertices_m) v = (r0 * v + shift).eval();
  const auto p = computeMassProperties(mesh, 2.0);
  const double m = 2.0 * 8 * h.prod();
  const Eigen::Vector3d expected(m / 3 * (h.y() * h.y() + h.z() * h.z()), m / 3 * (h.x() * h.x() + h.z() * h.z()),
                                 m / 3 * (h.x() * h.x() + h.y() * h.y()));
  for (int k = 0; k < 3; ++k) {
    CHECK_THAT(p.principal_inertia_kgm2[k], WithinRel(expected[k], 1e-10));
    CHECK_THAT(p.center_of_mass_m[k], WithinRel(shift[k], 1e-12));
  }
  CHECK((p.principal_to_mesh - r0).cwiseAbs().maxCoeff() < 1e-9);
  CHECK_THAT(p.principal_to_mesh.determinant(), WithinRel(1.0, 1e-12));
  CHECK((p.principal_to_mesh_q.toRotationMatrix() - r0).cwiseAbs().maxCoeff() < 1e-9);
  const Eigen::Matrix3d back = p.principal_to_mesh * p.principal_inertia_kgm2.asDiagonal() *
                               p.principal_to_mesh.transpose();
  CHECK((back - p.inertia_about_com_kgm2).cwiseAbs().maxCoeff() < 1e-9 * expected.sum());
}

TEST_CASE("a given mass scales the mesh inertia and a given centre of gravity shifts it by the parallel axis theorem",
          "[kernels][mass_properties]") {
  const Eigen::Vector3d h(2, 1, 0.5);
  const auto mesh_props = computeMassProperties(makeBoxMesh(Eigen::Vector3d::Zero(), h), 1000);
  ExplicitMassProperties given;
  given.mass_kg = 1234;
  given.center_of_gravity_m = Eigen::Vector3d(0, 0, -0.3);
  const auto p = applyExplicitMassProperties(mesh_props, given);
  const double m = 1234, a = 0.3;
  CHECK(p.mass_kg == m);
  CHECK_THAT(p.density_kgpm3, WithinRel(m / (8 * h.prod()), 1e-12));
  CHECK_THAT(p.principal_inertia_kgm2.x(), WithinRel(m / 3 * (h.y() * h.y() + h.z() * h.z()) + m * a * a, 1e-12));
  CHECK_THAT(p.principal_inertia_kgm2.y(), WithinRel(m / 3 * (h.x() * h.x() + h.z() * h.z()) + m * a * a, 1e-12));
  CHECK_THAT(p.principal_inertia_kgm2.z(), WithinRel(m / 3 * (h.x() * h.x() + h.y() * h.y()), 1e-12));
  CHECK(p.center_of_mass_m == *given.center_of_gravity_m);
}

TEST_CASE("a given inertia tensor replaces the mesh tensor and is diagonalised", "[kernels][mass_properties]") {
  const auto mesh_props = computeMassProperties(makeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 1)), 1);
  ExplicitMassProperties given;
  Eigen::Matrix3d t;
  t << 2, 1, 0, 1, 2, 0, 0, 0, 3;   // eigenvalues 1, 3, 3 (axes (1,-1,0), (1,1,0), z)
  given.inertia_kgm2 = t;
  const auto p = applyExplicitMassProperties(mesh_props, given);
  const Eigen::Matrix3d back = p.principal_to_mesh * p.principal_inertia_kgm2.asDiagonal() *
                               p.principal_to_mesh.transpose();
  CHECK((back - t).cwiseAbs().maxCoeff() < 1e-12);
  CHECK_THAT(p.principal_inertia_kgm2.sum(), WithinRel(7.0, 1e-12));   // the trace is invariant
  CHECK_THAT(p.principal_to_mesh.determinant(), WithinRel(1.0, 1e-12));
}

TEST_CASE("an unphysical inertia tensor is refused with the reason", "[kernels][mass_properties]") {
  Eigen::Matrix3d t = Eigen::Vector3d(1, 1, 3).asDiagonal();
  CHECK_THAT(inertiaTensorProblem(t), Catch::Matchers::Contains("sum of the other two"));
  CHECK_THAT(inertiaTensorProblem(Eigen::Vector3d(1, -1, 1).asDiagonal()), Catch::Matchers::Contains("positive"));
  Eigen::Matrix3d asym = Eigen::Matrix3d::Identity();
  asym(0, 1) = 0.1;
  CHECK_THAT(inertiaTensorProblem(asym), Catch::Matchers::Contains("symmetric"));
  CHECK(inertiaTensorProblem(Eigen::Matrix3d::Identity()).empty());
  ExplicitMassProperties given;
  given.inertia_kgm2 = t;
  const auto mesh_props = computeMassProperties(makeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 1)), 1);
  CHECK_THROWS_AS(applyExplicitMassProperties(mesh_props, given), std::invalid_argument);
}
