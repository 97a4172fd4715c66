// Fluid loads (Metrikin 2014, Sec. 5.3.1): buoyancy of clipped meshes and prisms against closed forms and a
// brute-force column integration, the drag law, the angular drag models, and floe/mesh consistency.
#include <catch2/catch.hpp>

#include "kernels/detail/floating_prism.hpp"
#include "kernels/dynamics/fluid_forces.hpp"
#include "kernels/random.hpp"

#include <cmath>
#include <vector>

using namespace icetank;

namespace {

Environment quietWater() {
  Environment e;
  e.current_mps.setZero();
  return e;
}

FluidBodyState at(const Eigen::Vector3d& p, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  FluidBodyState s;
  s.position_m = p;
  s.orientation = q;
  s.mass_kg = 1000;
  s.total_volume_m3 = 8;
  s.avg_length_m = 7.0 / 3.0;
  return s;
}

// A prism mesh of a convex CCW polygon extruded from -h/2 to h/2 (fan caps from vertex 0).
TriangleMesh prismMesh(const std::vector<Eigen::Vector2d>& poly, double h) {
  TriangleMesh m;
  const auto n = static_cast<std::uint32_t>(poly.size());
  for (const auto& v : poly) m.vertices_m.emplace_back(v.x(), v.y(), -0.5 * h);
  for (const auto& v : poly) m.vertices_m.emplace_back(v.x(), v.y(), 0.5 * h);
  for (std::uint32_t k = 1; k + 1 < n; ++k) {
    m.triangles.push_back({0, k + 1, k});              // bottom, seen from below
    m.triangles.push_back({n, n + k, n + k + 1});      // top
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t j = (k + 1) % n;
    m.triangles.push_back({k, j, n + j});
    m.triangles.push_back({k, n + j, n + k});
  }
  REQUIRE(m.buildConnectivity());
  return m;
}

// Brute-force oracle: column integration over a grid aligned with the polygon's axis-parallel edges, so that
// the cell set is exact and only the kinks of the immersion depth cost accuracy. Body frame; R22 > 0.
struct BruteForce {
  double volume = 0;
  Eigen::Vector3d centroid_body = Eigen::Vector3d::Zero();
};
template <class Inside>
BruteForce columnIntegral(const Inside& inside, double x0, double x1, double y0, double y1, int nx, int ny, double h,
                          const Eigen::Vector3d& position, const Eigen::Quaterniond& q) {
  const Eigen::Vector3d up = q.toRotationMatrix().row(2).transpose();
  const double dx = (x1 - x0) / nx, dy = (y1 - y0) / ny;
  BruteForce out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double x = x0 + (i + 0.5) * dx, y = y0 + (j + 0.5) * dy;
      if (!inside(x, y)) continue;
      // submerged where position.z + up.(x, y, z) <= 0, i.e. z <= s
      const double s = -(position.z() + up.x() * x + up.y() * y) / up.z();
      const double zt = std::min(std::max(s, -0.5 * h), 0.5 * h);
      const double len = zt + 0.5 * h;
      out.volume += len * dx * dy;
      moment += Eigen::Vector3d(x * len, y * len, 0.5 * (zt * zt - 0.25 * h * h)) * dx * dy;
    }
  out.centroid_body = moment / out.volume;
  return out;
}

}  // namespace

TEST_CASE("a box mesh's buoyancy is rho g V whether it floats, is fully submerged or is dry", "[kernels][fluid]") {
  const Environment env = quietWater();
  const TriangleMesh box = makeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(2, 1, 0.5));   // 4 x 2 x 1
  const double rho_g = env.water_density_kgpm3 * 9.81;

  SECTION("floating upright: V = L B d and the centre of buoyancy is at -d/2") {
    const auto q = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
    const FluidLoad f = computeMeshFluidLoad(box, at({3, -1, -0.3}, q), env);
    CHECK(f.submerged_volume_m3 == Approx(4 * 2 * 0.8).epsilon(1e-13));
    CHECK(f.force_N.z() == Approx(rho_g * 6.4).epsilon(1e-13));
    CHECK(f.force_N.head<2>().norm() == Approx(0).margin(1e-9));
    CHECK(f.center_of_buoyancy_m.x() == Approx(3).epsilon(1e-13));
    CHECK(f.center_of_buoyancy_m.y() == Approx(-1).epsilon(1e-13));
    CHECK(f.center_of_buoyancy_m.z() == Approx(-0.4).epsilon(1e-13));
    CHECK(f.wetted_area_m2 == Approx(8 + 2 * 0.8 * (4 + 2)).epsilon(1e-13));
    CHECK(f.torque_Nm.norm() == Approx(0).margin(1e-8));
  }
  SECTION("fully submerged in any orientation: V = 8 at the centre of the box") {
    const auto q = Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized()));
    const FluidLoad f = computeMeshFluidLoad(box, at({0, 0, -10}, q), env);
    CHECK(f.submerged_volume_m3 == Approx(8).epsilon(1e-13));
    CHECK(f.force_N.z() == Approx(rho_g * 8).epsilon(1e-13));
    CHECK((f.center_of_buoyancy_m - Eigen::Vector3d(0, 0, -10)).norm() == Approx(0).margin(1e-12));
    CHECK(f.wetted_area_m2 == Approx(2 * (8 + 4 + 2)).epsilon(1e-13));
  }
  SECTION("entirely above the water: no load at all") {
    const FluidLoad f = computeMeshFluidLoad(box, at({0, 0, 5}), env);
    CHECK(f.submerged_volume_m3 == 0);
    CHECK(f.force_N.norm() == 0);
    CHECK(f.wetted_area_m2 == 0);
  }
  SECTION("heeled with the waterline on the sides only: V = A (h/2 - z / R_zz), exactly") {
    const auto q = Eigen::Quaterniond(Eigen::AngleAxisd(0.15, Eigen::Vector3d::UnitX()));
    const double z = -0.05;
    const FluidLoad f = computeMeshFluidLoad(box, at({0, 0, z}, q), env);
    const double Rzz = q.toRotationMatrix()(2, 2);
    CHECK(f.submerged_volume_m3 == Approx(8 * (0.5 - z / Rzz)).epsilon(1e-13));
    CHECK(f.force_N.z() == Approx(rho_g * 8 * (0.5 - z / Rzz)).epsilon(1e-13));
    // The heeled box's centre of buoyancy moves to the low side: a righting moment about +x (heel is +x).
    CHECK(f.torque_Nm.x() < 0);
  }
}

TEST_CASE("a tilted concave prism's submerged volume and centroid match a brute-force column integral",
          "[kernels][fluid]") {
  // L-shaped floe: the cut crosses the top and the bottom faces as well as the sides.
  const std::vector<Eigen::Vector2d> L = {{-2, -1}, {2, -1}, {2, 0}, {-1, 0}, {-1, 2}, {-2, 2}};
  const auto inside = [](double x, double y) { return (y < 0) || (x < -1); };
  const double h = 0.6;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.25, Eigen::Vector3d(1, -2, 0).normalized()));
  const Eigen::Vector3d p(0.5, 0.2, -0.05);
  const Environment env = quietWater();
  FluidBodyState s = at(p, q);
  const FluidLoad f = computePrismFluidLoad(L.data(), static_cast<int>(L.size()), h, s, env);
  const BruteForce bf = columnIntegral(inside, -2, 2, -1, 2, 1600, 1200, h, p, q);
  REQUIRE(bf.volume > 0.5);
  REQUIRE(bf.volume < 5 * h * 0.95);   // partly dry: the test is about a real cut
  CHECK(f.submerged_volume_m3 == Approx(bf.volume).epsilon(1e-4));
  const Eigen::Vector3d cb_body = q.inverse() * (f.center_of_buoyancy_m - p);
  CHECK((cb_body - bf.centroid_body).norm() == Approx(0).margin(2e-4));
}

TEST_CASE("drag follows 1/2 rho |u| u (C_d A_proj + C_s A_sub) with the water current as the reference",
          "[kernels][fluid]") {
  const TriangleMesh box = makeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(2, 1, 0.5));   // 4 x 2 x 1
  Environment env = quietWater();
  env.current_mps = Eigen::Vector3d(0.3, 0, 0);
  const double rho = env.water_density_kgpm3, d = 0.8;
  const double A_sub = 8 + 2 * d * (4 + 2);
  FluidBodyState s = at({0, 0, -0.3});

  SECTION("moving ahead at 1 m/s against a 0.3 m/s following current: relative speed 0.7 m/s") {
    s.velocity_mps = Eigen::Vector3d(1, 0, 0);
    const FluidLoad f = computeMeshFluidLoad(box, s, env);
    const double u = 0.7;
    CHECK(f.projected_area_m2 == Approx(2 * d).epsilon(1e-13));
    CHECK(f.drag_N.x() == Approx(-0.5 * rho * u * u * (env.form_drag_coefficient * 2 * d +
                                                       env.skin_drag_coefficient * A_sub)).epsilon(1e-12));
    CHECK(f.drag_N.tail<2>().norm() == Approx(0).margin(1e-9));
  }
  SECTION("a diagonal flow sees the cosine-weighted areas of both facing sides") {
    s.velocity_mps = env.current_mps + Eigen::Vector3d(1, 1, 0);
    const FluidLoad f = computeMeshFluidLoad(box, s, env);
    const double c = std::sqrt(0.5);
    CHECK(f.projected_area_m2 == Approx(c * (2 * d + 4 * d)).epsilon(1e-13));
    const double mag = 0.5 * rho * 2.0 * (env.form_drag_coefficient * f.projected_area_m2 + env.skin_drag_coefficient * A_sub);
    CHECK(f.drag_N.x() == Approx(-mag * c).epsilon(1e-12));
    CHECK(f.drag_N.y() == Approx(-mag * c).epsilon(1e-12));
  }
  SECTION("a body drifting with the current feels no drag") {
    s.velocity_mps = env.current_mps;
    const FluidLoad f = computeMeshFluidLoad(box, s, env);
    CHECK(f.drag_N.norm() == 0);
  }
}

TEST_CASE("both angular drag models give the paper's torque for a yawing box", "[kernels][fluid]") {
  const TriangleMesh box = makeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(2, 1, 0.5));
  Environment env = quietWater();
  env.angular_drag_coefficient = 0.2;
  FluidBodyState s = at({0, 0, -0.3});   // V_sub = 6.4 of V = 8
  s.angular_velocity_radps = Eigen::Vector3d(0, 0, 0.5);
  const double l = 7.0 / 3.0, A_sub = 8 + 2 * 0.8 * 6;
  SECTION("Catto: -m (V_sub / V) C_a l_avg^2 Omega") {
    env.angular_drag_model = AngularDragModel::Catto;
    const FluidLoad f = computeMeshFluidLoad(box, s, env);
    CHECK(f.torque_Nm.z() == Approx(-1000 * 0.8 * 0.2 * l * l * 0.5).epsilon(1e-12));
  }
  SECTION("viscous: -1/2 rho C_a A_sub l_avg^3 |Omega| Omega") {
    env.angular_drag_model = AngularDragModel::Viscous;
    const FluidLoad f = computeMeshFluidLoad(box, s, env);
    CHECK(f.torque_Nm.z() == Approx(-0.5 * env.water_density_kgpm3 * 0.2 * A_sub * l * l * l * 0.25).epsilon(1e-12));
  }
}

TEST_CASE("a floe and a box mesh of the same shape get the same fluid load in any pose", "[kernels][fluid]") {
  FloeBuffers floes;
  FloeSpec spec;
  spec.outline_world_m = {{0, 0}, {5, 0}, {5, 2}, {0, 2}};
  spec.thickness_m = 0.7;
  floes.append({spec});
  std::vector<Eigen::Vector2d> body_outline;
  for (std::uint32_t k = 0; k < floes.vertexCount(0); ++k) body_outline.push_back(floes.vertexBody(0, k));
  const TriangleMesh mesh = prismMesh(body_outline, spec.thickness_m);

  for (int trial = 0; trial < 50; ++trial) {
    CounterRng rng(7, RandomStream::IceField, 0, static_cast<std::uint64_t>(trial));
    const Eigen::Vector3d axis = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    const Eigen::Quaterniond q(Eigen::AngleAxisd(rng.uniform(-3, 3), axis));
    const Eigen::Vector3d p(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-2, 2));
    const Eigen::Vector3d v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Eigen::Vector3d w(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    Environment env = quietWater();
    env.current_mps = Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0);
    env.angular_drag_model = trial % 2 ? AngularDragModel::Catto : AngularDragModel::Viscous;
    store3(floes.position_m, 0, p);
    storeQuat(floes.orientation, 0, q);
    store3(floes.velocity_mps, 0, v);
    store3(floes.angular_velocity_radps, 0, w);
    const FluidLoad a = computeFloeFluidLoad(floes, 0, env);
    FluidBodyState s = at(p, q);
    s.velocity_mps = v;
    s.angular_velocity_radps = w;
    s.mass_kg = floes.mass_kg(0);
    s.total_volume_m3 = 10 * 0.7;
    s.avg_length_m = meshAverageLength(mesh);
    const FluidLoad b = computeMeshFluidLoad(mesh, s, env);
    const double scale = 1 + b.force_N.norm();
    CHECK(a.submerged_volume_m3 == Approx(b.submerged_volume_m3).margin(1e-12));
    CHECK((a.force_N - b.force_N).norm() <= 1e-10 * scale);
    CHECK((a.torque_Nm - b.torque_Nm).norm() <= 1e-10 * scale * 6);
    CHECK(a.wetted_area_m2 == Approx(b.wetted_area_m2).margin(1e-11));
  }
}

TEST_CASE("the floating-prism closed form equals the face clip in every pose it accepts", "[kernels][fluid]") {
  // Oracle: the general face clip (PrismFluidPath::AlwaysClip), which the tests above check against closed
  // forms, a brute-force column integral and the mesh path. Concave L, a convex heptagon off the origin.
  const std::vector<std::vector<Eigen::Vector2d>> outlines = {
      {{-2, -1}, {2, -1}, {2, 0}, {-1, 0}, {-1, 2}, {-2, 2}},
      {{1.0, 0.2}, {2.5, 0.1}, {3.4, 1.0}, {3.1, 2.2}, {2.0, 2.9}, {0.9, 2.3}, {0.6, 1.1}}};
  int floating = 0, submerged = 0, dry = 0, clipped = 0;
  for (std::size_t o = 0; o < outlines.size(); ++o) {
    const auto& poly = outlines[o];
    const int n = static_cast<int>(poly.size());
    double area = 0;   // shoelace
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d& p = poly[static_cast<std::size_t>(k)];
      const Eigen::Vector2d& r = poly[static_cast<std::size_t>((k + 1) % n)];
      area += 0.5 * (p.x() * r.y() - r.x() * p.y());
    }
    for (int trial = 0; trial < 400; ++trial) {
      CounterRng rng(11, RandomStream::IceField, o, static_cast<std::uint64_t>(trial));
      const double h = rng.uniform(0.2, 1.5);
      // Half the poses are floating-like (tilts to 0.1 rad), half tilt up to 70 degrees (the closed form stops
      // at 60); heights from dry to fully submerged.
      const Eigen::Vector3d axis(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.2, 0.2));
      const double tilt_rad = trial % 2 ? rng.uniform(-0.1, 0.1) : rng.uniform(-1.22, 1.22);
      const Eigen::Quaterniond q(Eigen::AngleAxisd(tilt_rad, axis.normalized()));
      const double z = trial % 4 == 0 ? rng.uniform(-4, 4) : rng.uniform(-0.6, 0.6) * h;
      FluidBodyState s = at(Eigen::Vector3d(rng.uniform(-3, 3), rng.uniform(-3, 3), z), q);
      s.velocity_mps = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.3, 0.3));
      s.angular_velocity_radps = Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-1, 1));
      Environment env = quietWater();
      env.current_mps = Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0);

      const Eigen::Vector3d up = q.toRotationMatrix().row(2).transpose();
      detail::SubmergedSums sums;
      const Eigen::Vector3d flow = Eigen::Vector3d::UnitX();
      const auto vertex = [&](int k) { return poly[static_cast<std::size_t>(k)]; };
      const bool closed =
          detail::floatingPrismSums(vertex, n, h, detail::outlineMoments(vertex, n), up, z, flow, sums);
      const FluidLoad a = computePrismFluidLoad(poly.data(), n, h, s, env, PrismFluidPath::ClosedFormWhenFloating);
      const FluidLoad b = computePrismFluidLoad(poly.data(), n, h, s, env, PrismFluidPath::AlwaysClip);
      if (!closed) {
        ++clipped;
        REQUIRE(a.force_N == b.force_N);   // declined: the clip itself ran
        continue;
      }
      const double full_m3 = area * h;
      if (b.submerged_volume_m3 == 0) ++dry;
      else if (std::abs(b.submerged_volume_m3 - full_m3) < 1e-9 * full_m3) ++submerged;
      else ++floating;
      const double scale = 1 + b.force_N.norm();
      CHECK(a.submerged_volume_m3 == Approx(b.submerged_volume_m3).epsilon(1e-12).margin(1e-13));
      CHECK((a.center_of_buoyancy_m - b.center_of_buoyancy_m).norm() <= 1e-11 * (1 + b.center_of_buoyancy_m.norm()));
      CHECK(a.wetted_area_m2 == Approx(b.wetted_area_m2).epsilon(1e-12).margin(1e-13));
      CHECK(a.projected_area_m2 == Approx(b.projected_area_m2).epsilon(1e-12).margin(1e-13));
      CHECK((a.force_N - b.force_N).norm() <= 1e-11 * scale);
      CHECK((a.torque_Nm - b.torque_Nm).norm() <= 1e-11 * scale * 4);
    }
  }
  // Every branch was exercised: floating, fully submerged, dry, and declined (clipped).
  CHECK(floating > 200);
  CHECK(dry > 5);
  CHECK(submerged > 5);
  CHECK(clipped > 50);
}

TEST_CASE("a floe's cached outline moments give the clip's fluid load in floating poses", "[kernels][fluid]") {
  // The floe path reads its moments from FloeBuffers::waterplane_moments and takes Sx = Sy = Ixy = 0 in the
  // body frame; the oracle is the face clip of the same body-frame outline.
  FloeBuffers floes;
  FloeSpec spec;
  spec.outline_world_m = {{3, 1}, {8, 2}, {9, 5}, {6, 4}, {4, 7}, {2, 4}};   // concave, off the origin, rotated
  spec.thickness_m = 0.9;
  floes.append({spec});
  std::vector<Eigen::Vector2d> body;
  for (std::uint32_t k = 0; k < floes.vertexCount(0); ++k) body.push_back(floes.vertexBody(0, k));
  const detail::OutlineMoments m = detail::outlineMoments([&](int k) { return body[static_cast<std::size_t>(k)]; },
                                                          static_cast<int>(body.size()));
  CHECK(std::abs(m.sx_m3) <= 1e-12 * m.area_m2);   // the body frame is the centroid ...
  CHECK(std::abs(m.ixy_m4) <= 1e-12 * (m.ixx_m4 + m.iyy_m4));   // ... and the principal axes
  int closed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    CounterRng rng(5, RandomStream::IceField, 1, static_cast<std::uint64_t>(trial));
    const Eigen::Vector3d axis(rng.uniform(-1, 1), rng.uniform(-1, 1), 0);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(rng.uniform(-0.08, 0.08), axis.normalized()) *
                               Eigen::AngleAxisd(rng.uniform(-3, 3), Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d p(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-0.45, 0.2));
    store3(floes.position_m, 0, p);
    storeQuat(floes.orientation, 0, q);
    store3(floes.velocity_mps, 0, Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.2, 0.2)));
    store3(floes.angular_velocity_radps, 0, Eigen::Vector3d(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-1, 1)));
    Environment env = quietWater();
    env.current_mps = Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0);
    const FluidLoad a = computeFloeFluidLoad(floes, 0, env, PrismFluidPath::ClosedFormWhenFloating);
    const FluidLoad b = computeFloeFluidLoad(floes, 0, env, PrismFluidPath::AlwaysClip);
    closed += a.force_N != b.force_N;   // bits differ only where the closed form ran
    const double scale = 1 + b.force_N.norm();
    CHECK(a.submerged_volume_m3 == Approx(b.submerged_volume_m3).epsilon(1e-12).margin(1e-13));
    CHECK(a.wetted_area_m2 == Approx(b.wetted_area_m2).epsilon(1e-12).margin(1e-13));
    CHECK(a.projected_area_m2 == Approx(b.projected_area_m2).epsilon(1e-12).margin(1e-13));
    CHECK((a.force_N - b.force_N).norm() <= 1e-11 * scale);
    CHECK((a.torque_Nm - b.torque_Nm).norm() <= 1e-11 * scale * 8);
  }
  CHECK(closed > 100);
}

TEST_CASE("the floe kernel adds gravity plus the scalar fluid load to every floe", "[kernels][fluid]") {
  FloeBuffers floes;
  std::vector<FloeSpec> specs;
  for (int i = 0; i < 700; ++i) {   // above the serial cut-off, so the kernel really runs in parallel
    CounterRng rng(3, RandomStream::IceField, 0, static_cast<std::uint64_t>(i));
    FloeSpec s;
    const double r = rng.uniform(0.5, 3);
    const int n = rng.integer(3, 9);
    for (int k = 0; k < n; ++k) {
      const double t = 2 * M_PI * k / n;
      s.outline_world_m.emplace_back(10.0 * i + r * std::cos(t), r * std::sin(t));
    }
    s.thickness_m = rng.uniform(0.2, 1.5);
    s.center_z_m = rng.uniform(-0.5, 0.5);
    s.velocity_mps = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), 0);
    s.angular_velocity_radps = Eigen::Vector3d(0.1 * rng.uniform(-1, 1), 0, rng.uniform(-1, 1));
    specs.push_back(s);
  }
  floes.append(specs);
  Environment env;
  env.current_mps = Eigen::Vector3d(0.2, -0.1, 0);
  for (int c = 0; c < 3; ++c) floes.force_N(5, c) = 1.0;   // loads are added, not overwritten
  applyFloeGravityAndFluid(floes, env, {IceMaterial{}});
  for (std::int64_t i = 0; i < floes.size(); ++i) {
    const FluidLoad f = computeFloeFluidLoad(floes, i, env);
    Eigen::Vector3d expected = f.force_N + floes.mass_kg(i) * env.gravity_mps2;
    if (i == 5) expected += Eigen::Vector3d::Ones();
    REQUIRE(load3(floes.force_N, i) == expected);   // bitwise: same code, any thread count
    REQUIRE(load3(floes.torque_Nm, i) == f.torque_Nm);
  }
}
