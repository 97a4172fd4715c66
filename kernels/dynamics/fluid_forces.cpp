#include "kernels/dynamics/fluid_forces.hpp"

#include "kernels/assert.hpp"
#include "kernels/buffer.hpp"
#include "kernels/detail/floating_prism.hpp"
#include "kernels/detail/submerged_faces.hpp"
#include "kernels/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace icetank {

namespace {

// What every path shares once the faces are summed: the body's rotation, the apex on the water plane and the
// relative flow direction, all in the body frame (clipping in the body frame avoids transforming vertices).
struct BodyFrameSetup {
  Eigen::Matrix3d R;               // body -> world
  Eigen::Vector3d up_body;         // world +z in body coordinates (third row of R)
  Eigen::Vector3d apex_body_m;     // (x, y, 0) below/above the CoM, a point on the water plane
  Eigen::Vector3d flow_dir_body;   // unit CoM velocity relative to the water, or zero
  double com_height_m;             // world z of the body origin
};

ICETANK_KERNEL ICETANK_FORCE_INLINE BodyFrameSetup setUp(const FluidBodyState& s, const Environment& env) {
  BodyFrameSetup b;
  b.R = s.orientation.toRotationMatrix();
  b.up_body = b.R.row(2).transpose();
  b.com_height_m = s.position_m.z();
  b.apex_body_m = -b.com_height_m * b.up_body;   // R * apex = (0, 0, -z): the CoM's projection on z = 0
  const Eigen::Vector3d u = s.velocity_mps - env.current_mps;
  const double speed = u.norm();
  b.flow_dir_body = speed > 0.0 ? Eigen::Vector3d(b.R.transpose() * (u / speed)) : Eigen::Vector3d::Zero();
  return b;
}

// Forces from the face sums (the formulas in the header comment). Sums are in the body frame.
ICETANK_KERNEL ICETANK_FORCE_INLINE FluidLoad assemble(const detail::SubmergedSums& sums, const BodyFrameSetup& b, const FluidBodyState& s,
                   const Environment& env) {
  FluidLoad out;
  out.center_of_buoyancy_m = s.position_m;
  if (!(sums.volume_m3 > 0.0)) return out;
  const double rho = env.water_density_kgpm3;
  const Eigen::Vector3d arm = b.R * (sums.volume_moment_m4 / sums.volume_m3);   // r_c - r_CoM, world
  out.submerged_volume_m3 = sums.volume_m3;
  out.center_of_buoyancy_m = s.position_m + arm;
  out.wetted_area_m2 = sums.wetted_area_m2;
  out.projected_area_m2 = sums.projected_area_m2;
  out.buoyancy_N = -env.gravity_mps2 * (rho * sums.volume_m3);
  const Eigen::Vector3d u_c = s.velocity_mps + s.angular_velocity_radps.cross(arm) - env.current_mps;
  const double area_coeff = env.form_drag_coefficient * sums.projected_area_m2 +
                            env.skin_drag_coefficient * sums.wetted_area_m2;
  // Both drags are -k x with k >= 0 (k depends on |x| for the quadratic laws). Linearly implicit over the
  // step (header): -k x / (1 + k dt / m), which never reverses x within a step, however stiff k dt / m is.
  const double k_lin = 0.5 * rho * u_c.norm() * area_coeff;
  const double lin_factor = s.implicit_dt_s > 0 && s.mass_kg > 0 ? 1.0 / (1.0 + k_lin * s.implicit_dt_s / s.mass_kg) : 1.0;
  out.drag_N = (-k_lin * lin_factor) * u_c;
  const Eigen::Vector3d& w = s.angular_velocity_radps;
  const double l = s.avg_length_m;
  double k_ang = 0;
  if (env.angular_drag_model == AngularDragModel::Catto) {
    const double fraction = s.total_volume_m3 > 0.0 ? sums.volume_m3 / s.total_volume_m3 : 0.0;
    k_ang = s.mass_kg * fraction * env.angular_drag_coefficient * l * l;
  } else {
    k_ang = 0.5 * rho * env.angular_drag_coefficient * sums.wetted_area_m2 * l * l * l * w.norm();
  }
  double ang_factor = 1.0;
  const double w2 = w.squaredNorm();
  if (s.implicit_dt_s > 0 && w2 > 0 && s.inv_inertia_body_perkgm2.minCoeff() > 0) {
    // Moment of inertia about the spin axis: w_b^T diag(I) w_b / |w|^2, w_b the spin in the body frame.
    const Eigen::Vector3d w_body = b.R.transpose() * w;
    const double I_axis = w_body.cwiseProduct(w_body).dot(s.inv_inertia_body_perkgm2.cwiseInverse()) / w2;
    ang_factor = 1.0 / (1.0 + k_ang * s.implicit_dt_s / I_axis);
  }
  out.drag_torque_Nm = (-k_ang * ang_factor) * w;
  out.force_N = out.buoyancy_N + out.drag_N;
  out.torque_Nm = out.drag_torque_Nm + arm.cross(out.force_N);
  return out;
}

// Face sums of a prism (top, bottom, one quad per outline edge) cut by the water plane. `vertex(k)` gives
// outline vertex k in the body frame; the outline is CCW seen from +z.
template <class VertexAt>
ICETANK_KERNEL detail::SubmergedSums clippedPrismSums(const VertexAt& vertex, int n, double thickness_m, const BodyFrameSetup& b) {
  detail::SubmergedSums sums;
  const double hz = 0.5 * thickness_m;
  const Eigen::Vector3d& up = b.up_body;
  const double z0 = b.com_height_m;
  auto height = [&](double x, double y, double z) { return z0 + up.x() * x + up.y() * y + up.z() * z; };
  // Top (+z, CCW) and bottom (-z, the outline reversed so that it is CCW about -z).
  for (int side = 0; side < 2; ++side) {
    const double z = side == 0 ? hz : -hz;
    const auto idx = [&](int k) { return side == 0 ? k : n - 1 - k; };
    const auto face = detail::clipFaceBelowWater(
        n, Eigen::Vector3d(0, 0, side == 0 ? 1.0 : -1.0),
        [&](int k) { const Eigen::Vector2d v = vertex(idx(k)); return Eigen::Vector3d(v.x(), v.y(), z); },
        [&](int k) { const Eigen::Vector2d v = vertex(idx(k)); return height(v.x(), v.y(), z); });
    sums.addFace(face, b.apex_body_m, b.flow_dir_body);
  }
  // Sides: edge a -> b of a CCW outline has its outward normal on the right, (dy, -dx).
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d a = vertex(k), c = vertex(k + 1 == n ? 0 : k + 1);
    const Eigen::Vector2d d = c - a;
    const double len = d.norm();
    if (!(len > 0.0)) continue;
    const Eigen::Vector3d normal(d.y() / len, -d.x() / len, 0.0);
    const Eigen::Vector3d q[4] = {{a.x(), a.y(), -hz}, {c.x(), c.y(), -hz}, {c.x(), c.y(), hz}, {a.x(), a.y(), hz}};
    const auto face = detail::clipFaceBelowWater(
        4, normal, [&](int j) { return q[j]; }, [&](int j) { return height(q[j].x(), q[j].y(), q[j].z()); });
    sums.addFace(face, b.apex_body_m, b.flow_dir_body);
  }
  return sums;
}

// The closed form of a floating prism where it applies (kernels/detail/floating_prism.hpp), else the clip.
template <class VertexAt>
ICETANK_KERNEL detail::SubmergedSums prismSums(const VertexAt& vertex, int n, double thickness_m, const detail::OutlineMoments& m,
                                const BodyFrameSetup& b, PrismFluidPath path) {
  detail::SubmergedSums sums;
  if (path == PrismFluidPath::ClosedFormWhenFloating &&
      detail::floatingPrismSums(vertex, n, thickness_m, m, b.up_body, b.com_height_m, b.flow_dir_body, sums))
    return sums;
  return clippedPrismSums(vertex, n, thickness_m, b);
}

template <class VertexAt>
double prismAverageLength(const VertexAt& vertex, int n, double thickness_m) {
  Eigen::Vector2d lo = vertex(0), hi = vertex(0);
  for (int k = 1; k < n; ++k) {
    lo = lo.cwiseMin(vertex(k));
    hi = hi.cwiseMax(vertex(k));
  }
  return ((hi.x() - lo.x()) + (hi.y() - lo.y()) + thickness_m) / 3.0;
}

}  // namespace

double meshVolume(const TriangleMesh& mesh) {
  double six_v = 0;
  for (const auto& t : mesh.triangles)
    six_v += mesh.vertices_m[t[0]].dot(mesh.vertices_m[t[1]].cross(mesh.vertices_m[t[2]]));
  return six_v / 6.0;
}

double meshAverageLength(const TriangleMesh& mesh) {
  if (mesh.vertices_m.empty()) return 0.0;
  Eigen::Vector3d lo = mesh.vertices_m[0], hi = mesh.vertices_m[0];
  for (const auto& v : mesh.vertices_m) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).sum() / 3.0;
}

FluidLoad computeMeshFluidLoad(const TriangleMesh& mesh, const FluidBodyState& state, const Environment& env) {
  const BodyFrameSetup b = setUp(state, env);
  detail::SubmergedSums sums;
  const auto& V = mesh.vertices_m;
  for (const auto& t : mesh.triangles) {
    const double h[3] = {b.com_height_m + b.up_body.dot(V[t[0]]), b.com_height_m + b.up_body.dot(V[t[1]]),
                         b.com_height_m + b.up_body.dot(V[t[2]])};
    if (h[0] > 0.0 && h[1] > 0.0 && h[2] > 0.0) continue;   // dry
    const Eigen::Vector3d cross = (V[t[1]] - V[t[0]]).cross(V[t[2]] - V[t[0]]);
    const double len = cross.norm();
    if (!(len > 0.0)) continue;   // degenerate triangle: no area, no contribution
    const auto face = detail::clipFaceBelowWater(
        3, cross / len, [&](int k) { return V[t[k]]; }, [&](int k) { return h[k]; });
    sums.addFace(face, b.apex_body_m, b.flow_dir_body);
  }
  return assemble(sums, b, state, env);
}

FluidLoad computeFluidLoad(const RigidBody& body, const Environment& env, double implicit_drag_dt_s) {
  if (!body.fluid_mesh) {
    FluidLoad none;
    none.center_of_buoyancy_m = body.position_m;
    return none;
  }
  FluidBodyState s;
  s.position_m = body.position_m;
  s.orientation = body.orientation;
  s.velocity_mps = body.velocity_mps;
  s.angular_velocity_radps = body.angular_velocity_radps;
  s.mass_kg = body.mass_kg;
  s.total_volume_m3 = body.fluid_mesh_volume_m3 > 0 ? body.fluid_mesh_volume_m3 : meshVolume(*body.fluid_mesh);
  s.avg_length_m = body.fluid_mesh_avg_length_m > 0 ? body.fluid_mesh_avg_length_m : meshAverageLength(*body.fluid_mesh);
  if (body.inv_mass_perkg > 0 && body.inv_inertia_body_perkgm2.minCoeff() > 0) {
    s.implicit_dt_s = implicit_drag_dt_s;
    s.inv_inertia_body_perkgm2 = body.inv_inertia_body_perkgm2;
  }
  return computeMeshFluidLoad(*body.fluid_mesh, s, env);
}

FluidLoad computePrismFluidLoad(const Eigen::Vector2d* outline, int n, double thickness_m,
                                const FluidBodyState& state, const Environment& env, PrismFluidPath path) {
  const BodyFrameSetup b = setUp(state, env);
  const auto vertex = [&](int k) { return outline[k]; };
  FluidBodyState s = state;
  if (!(s.avg_length_m > 0)) s.avg_length_m = prismAverageLength(vertex, n, thickness_m);
  return assemble(prismSums(vertex, n, thickness_m, detail::outlineMoments(vertex, n), b, path), b, s, env);
}

namespace {
// The floe columns the fluid load reads, copied out of FloeBuffers (Views are cheap handles), so that the
// kernel lambda captures Views and not the struct.
struct FloeFluidViews {
  Vec3Buffer pos, vel, omega;
  QuatBuffer ori;
  Buffer<std::uint32_t> voff;
  Vec2Buffer verts;
  Buffer<double> thick, area, mass;
  Vec3Buffer inv_inertia;
  Kokkos::View<double* [6]> moments;

  explicit FloeFluidViews(const FloeBuffers& f)
      : pos(f.position_m), vel(f.velocity_mps), omega(f.angular_velocity_radps), ori(f.orientation),
        voff(f.vertex_offset), verts(f.vertices_m), thick(f.thickness_m), area(f.area_m2), mass(f.mass_kg),
        inv_inertia(f.inv_inertia_body_perkgm2), moments(f.waterplane_moments) {}

  ICETANK_KERNEL FluidLoad load(Index i, const Environment& env, PrismFluidPath path, double implicit_drag_dt_s) const {
    const std::uint32_t begin = voff(i);
    const int nv = static_cast<int>(voff(i + 1) - begin);
    const auto vertex = [&](int k) { return Eigen::Vector2d(verts(begin + k, 0), verts(begin + k, 1)); };
    const double h = thick(i);
    FluidBodyState s;
    s.position_m = load3(pos, i);
    s.orientation = loadQuat(ori, i);
    s.velocity_mps = load3(vel, i);
    s.angular_velocity_radps = load3(omega, i);
    s.mass_kg = mass(i);
    s.total_volume_m3 = area(i) * h;
    s.avg_length_m = moments(i, 5);
    s.implicit_dt_s = implicit_drag_dt_s;
    s.inv_inertia_body_perkgm2 = load3(inv_inertia, i);   // inverted only where a spin needs it
    // The floe's body frame is its outline's centroid and principal axes: Sx = Sy = Ixy = 0.
    detail::OutlineMoments m;
    m.area_m2 = area(i);
    m.ixx_m4 = moments(i, 0);
    m.iyy_m4 = moments(i, 1);
    m.perimeter_m = moments(i, 2);
    m.lx_m2 = moments(i, 3);
    m.ly_m2 = moments(i, 4);
    const BodyFrameSetup b = setUp(s, env);
    return assemble(prismSums(vertex, nv, h, m, b, path), b, s, env);
  }
};
}  // namespace

FluidLoad computeFloeFluidLoad(const FloeBuffers& floes, std::int64_t i, const Environment& env, PrismFluidPath path,
                                double implicit_drag_dt_s) {
  return FloeFluidViews(floes).load(i, env, path, implicit_drag_dt_s);
}

void applyFloeGravityAndFluid(FloeBuffers& floes, const Environment& env, const std::vector<IceMaterial>& materials,
                              double implicit_drag_dt_s, PrismFluidPath path) {
  const Index n = floes.size();
  // Every floe's material indexes `materials`: set-up and fracture give only existing indices, and a
  // checkpoint naming another is refused on load (kernels/world/world_state.cpp), so this is an invariant,
  // asserted in the kernel (kernels/assert.hpp) rather than re-checked by a pass of its own every step.
  const auto material = floes.material;
  const std::size_t n_materials = materials.size();
  const FloeFluidViews views(floes);
  const auto pos = floes.position_m;
  const auto radius = floes.bounding_radius_m, mass = floes.mass_kg;
  const auto force = floes.force_N, torque = floes.torque_Nm;
  const Environment e = env;
  parallelFor("icetank::fluid::floes", n, [=](Index i) {
    ICETANK_ASSERT(material(i) < n_materials, "a floe's material indexes World::ice_materials");
    Eigen::Vector3d f = mass(i) * e.gravity_mps2;
    Eigen::Vector3d tau = Eigen::Vector3d::Zero();
    if (pos(i, 2) - radius(i) < 0.0) {   // else entirely above the water: gravity only
      const FluidLoad load = views.load(i, e, path, implicit_drag_dt_s);
      f += load.force_N;
      tau += load.torque_Nm;
    }
    force(i, 0) += f.x();
    force(i, 1) += f.y();
    force(i, 2) += f.z();
    torque(i, 0) += tau.x();
    torque(i, 1) += tau.y();
    torque(i, 2) += tau.z();
  });
}

}  // namespace icetank
