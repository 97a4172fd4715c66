#include "scenarios/scene/scene_builder.hpp"
#include "scenarios/icefield/spatial_order.hpp"

#include "kernels/types/input_error.hpp"
#include "io/obj_mesh.hpp"
#include "kernels/dynamics/external_loads.hpp"
#include "kernels/dynamics/fluid_forces.hpp"
#include "kernels/mass_properties.hpp"
#include "kernels/math/orientation.hpp"
#include "scenarios/scene/hulls.hpp"
#include "scenarios/icefield/floe_list_validation.hpp"
#include "scenarios/icefield/ice_field.hpp"

#include <cmath>
#include <memory>
#include <sstream>

namespace icetank {

namespace {

// Largest distance [m] of a scaled hull point from the hull's origin: far beyond any ship, and small enough
// that a scale like 1e308 is refused before it makes the mesh and every load infinite.
constexpr double kMaxHullExtent_m = 1e9;

// A built-in hull at the scenario's scale: lengths (parameters ending in _m) scale with lambda, angles and
// counts do not.
HullMeshes builtinHull(const VesselSpec& v, const std::string& file) {
  std::vector<std::pair<std::string, double>> params = v.builtin_parameters;
  for (auto& [k, val] : params)
    if (k.size() > 2 && k.compare(k.size() - 2, 2, "_m") == 0) {
      val *= v.scale;
      if (!std::isfinite(val) || std::abs(val) > kMaxHullExtent_m)
        throw InputError(file, "/scenario/scene/vessel/scale",
                         "scale " + std::to_string(v.scale) + " makes the hull's " + k + " " + std::to_string(val) +
                             " m; expected a scale that keeps the hull within 1e9 m");
    }
  return makeHullByName(v.builtin_hull, params, file);
}

// Submerged volume of `mesh` (body frame) at a pose, through the fluid-load kernel with the body at rest.
double submergedVolume(const std::shared_ptr<const TriangleMesh>& mesh, const Eigen::Vector3d& p,
                       const Eigen::Quaterniond& q) {
  RigidBody probe;
  probe.motion = MotionType::Dynamic;
  probe.fluid_mesh = mesh;
  probe.position_m = p;
  probe.orientation = q;
  probe.setMass(1.0, Eigen::Vector3d::Ones());
  Environment env;
  return computeFluidLoad(probe, env).submerged_volume_m3;
}

// Vessel creation, Metrikin Sec. 4.1: load and scale the meshes, mass properties of the fluid mesh, body
// frame at the centre of mass on the principal axes, Q_init = Q_user * Q_principal.
RigidBody makeVessel(const Scenario& sc, const Environment& env, SceneInfo& info) {
  const VesselSpec& v = sc.scene.vessel;
  TriangleMesh fluid;
  std::vector<ConvexPolyhedron> pieces;
  if (!v.builtin_hull.empty()) {
    HullMeshes h = builtinHull(v, sc.source_path);
    fluid = std::move(h.fluid);
    pieces = std::move(h.collision);
  } else {
    fluid = loadFluidMesh(v.fluid_mesh_path, v.scale);
    pieces = loadCollisionPieces(v.collision_mesh_path, v.scale);
  }
  // A mesh file scaled beyond kMaxHullExtent_m: say which value to change.
  for (const auto& p : fluid.vertices_m)
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxHullExtent_m)
      throw InputError(sc.source_path, "/scenario/scene/vessel/scale",
                       "the scaled hull reaches " + std::to_string(p.cwiseAbs().maxCoeff()) +
                           " m from its origin; expected a scale that keeps the hull within 1e9 m");
  MeshMassProperties mp = computeMassProperties(fluid, 1.0);

  // Mass: as given, or the displacement of the mesh at the initial pose (the vessel floats as placed).
  const Eigen::Quaterniond q_user =
      quaternionFromCardan(v.initial_rpy_rad.x(), v.initial_rpy_rad.y(), v.initial_rpy_rad.z());
  double mass = v.mass_kg;
  if (mass <= 0) {
    // The mesh origin sits at initial_position - q_user * cog (the CoG is what the scenario places).
    auto mesh_ptr = std::make_shared<TriangleMesh>(fluid);
    const Eigen::Vector3d cog = v.center_of_gravity_m.value_or(mp.center_of_mass_m);
    const Eigen::Vector3d origin = v.initial_position_m - q_user * cog;
    mass = env.water_density_kgpm3 * submergedVolume(mesh_ptr, origin, q_user);
    if (mass <= 0)
      throw InputError(sc.source_path, "/scenario/scene/vessel/initial_position_m",
                       "the vessel's fluid mesh is out of the water at the initial position; give <mass_kg> or lower "
                       "the vessel so that it displaces water");
  }
  ExplicitMassProperties given;
  given.mass_kg = mass;
  given.center_of_gravity_m = v.center_of_gravity_m;
  given.inertia_kgm2 = v.inertia_kgm2;
  mp = applyExplicitMassProperties(mp, given);

  // Body frame: origin at the centre of mass, axes along the principal axes: v_body = R^T (v_mesh - cog).
  const Eigen::Matrix3d Rt = mp.principal_to_mesh.transpose();
  const Eigen::Vector3d cog = mp.center_of_mass_m;
  for (auto& p : fluid.vertices_m) p = Rt * (p - cog);
  fluid.buildConnectivity();
  std::vector<ConvexPolyhedron> body_pieces;
  for (const ConvexPolyhedron& c : pieces) {
    std::vector<Eigen::Vector3d> verts;
    for (const auto& p : c.vertices_m) verts.push_back(Rt * (p - cog));
    std::vector<std::vector<std::uint32_t>> faces;
    for (std::size_t f = 0; f + 1 < c.face_vertex_offset.size(); ++f)
      faces.emplace_back(c.face_vertices.begin() + c.face_vertex_offset[f],
                         c.face_vertices.begin() + c.face_vertex_offset[f + 1]);
    body_pieces.push_back(makeConvexPolyhedron(std::move(verts), faces, c.name));
  }

  RigidBody b;
  b.name = "vessel";
  b.role = BodyRole::Vessel;
  b.motion = sc.scene.type.kind == SimulationType::Kind::Fixed ? MotionType::Kinematic : MotionType::Dynamic;
  b.position_m = v.initial_position_m;
  b.orientation = (q_user * mp.principal_to_mesh_q).normalized();
  b.velocity_mps = v.initial_velocity_mps;
  b.angular_velocity_radps = v.initial_angular_velocity_radps;
  b.setMass(mp.mass_kg, mp.principal_inertia_kgm2);
  auto mesh = std::make_shared<TriangleMesh>(std::move(fluid));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& p : mesh->vertices_m) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  b.fluid_mesh_volume_m3 = mp.volume_m3;
  b.fluid_mesh_avg_length_m = ((hi - lo).sum()) / 3.0;   // l_avg, Sec. 5.3.1
  b.fluid_mesh = mesh;
  b.collision_pieces = std::move(body_pieces);
  b.updateAabb();

  info.vessel_mass_kg = mp.mass_kg;
  info.vessel_inertia_kgm2 = mp.principal_inertia_kgm2;
  info.vessel_displacement_m3 = submergedVolume(mesh, b.position_m, b.orientation);
  return b;
}

// Tank boundaries (Sec. 4, Fig. 5): four static cuboids around [0, L] x [-W/2, W/2], as deep as the tank.
void addWalls(World& w, const TankSpec& t) {
  const double thick = std::max(1.0, 0.05 * std::max(t.length_m, t.width_m));
  const double zc = 0.0, hz = 0.5 * t.depth_m + 1.0;   // from below the keel to above the ice
  const double L = t.length_m, W = t.width_m;
  struct Wall {
    const char* name;
    Eigen::Vector3d c, h;
  } walls[] = {
      {"wall_x_min", {-0.5 * thick, 0, zc}, {0.5 * thick, 0.5 * W + thick, hz}},
      {"wall_x_max", {L + 0.5 * thick, 0, zc}, {0.5 * thick, 0.5 * W + thick, hz}},
      {"wall_y_min", {0.5 * L, -0.5 * W - 0.5 * thick, zc}, {0.5 * L, 0.5 * thick, hz}},
      {"wall_y_max", {0.5 * L, 0.5 * W + 0.5 * thick, zc}, {0.5 * L, 0.5 * thick, hz}},
  };
  for (const Wall& wall : walls) {
    RigidBody b;
    b.name = wall.name;
    b.role = BodyRole::Wall;
    b.motion = MotionType::Static;
    b.position_m = wall.c;
    b.collision_pieces.push_back(makeBox(Eigen::Vector3d::Zero(), wall.h, wall.name));
    b.updateAabb();
    w.bodies.push_back(std::move(b));
  }
}

}  // namespace

World buildWorld(const Scenario& sc, SceneInfo& info) {
  World w;
  const SceneSettings& s = sc.scene;
  w.env.gravity_mps2 = s.gravity_mps2;
  w.env.water_density_kgpm3 = s.fluid.density_kgpm3;
  w.env.form_drag_coefficient = s.fluid.form_drag_coefficient;
  w.env.skin_drag_coefficient = s.fluid.skin_drag_coefficient;
  w.env.angular_drag_coefficient = s.fluid.angular_drag_coefficient;
  w.env.angular_drag_model = s.fluid.angular_drag_model;
  w.env.current_mps = s.fluid.current_mps;
  w.ice_materials = {IceMaterial{s.ice.density_kgpm3, s.ice.youngs_modulus_Pa, s.ice.poisson_ratio}};
  for (int k = 0; k < 3; ++k) w.contact[k] = s.contact[k];

  if (s.tank.walls) addWalls(w, s.tank);

  if (s.vessel.present) {
    w.bodies.push_back(makeVessel(sc, w.env, info));
    w.vessel = static_cast<int>(w.bodies.size() - 1);
    RigidBody& vessel = w.bodies.back();
    if (s.type.kind == SimulationType::Kind::Towing) {
      // Sec. 4.2: a kinematic carriage above the vessel moving along X at the towing speed; the vessel starts
      // with the same velocity (initial synchronisation); the joint sits at the given height or the CoG's.
      RigidBody c;
      c.name = "carriage";
      c.role = BodyRole::Carriage;
      c.motion = MotionType::Kinematic;
      c.position_m = Eigen::Vector3d(vessel.position_m.x(), vessel.position_m.y(), s.type.towing.carriage_height_m);
      c.velocity_mps = Eigen::Vector3d(s.type.towing.speed_mps, 0, 0);
      c.updateAabb();
      vessel.velocity_mps = c.velocity_mps;
      info.joint_point_m = Eigen::Vector3d(vessel.position_m.x(), vessel.position_m.y(),
                                           s.type.towing.joint_height_m.value_or(vessel.position_m.z()));
      w.bodies.push_back(std::move(c));
      w.carriage = static_cast<int>(w.bodies.size() - 1);
    }
  }

  if (s.ice_field.kind != IceFieldSpec::Kind::None) {
    IceFieldResult field = generateIceField(s.ice_field, s.ice, s.fluid, s.tank, sc.source_path);
    // Listed floes may sit inside the hull; the vessel pose is known only here (generators keep clear of it
    // or the scenario places the vessel in open water by design).
    if (s.ice_field.kind == IceFieldSpec::Kind::File && w.vessel >= 0)
      icefield::validateFloesClearOfVessel(field.floes, {s.ice_field.floe_file_path, field.floe_file_lines},
                                           w.bodies[static_cast<std::size_t>(w.vessel)]);
    for (FloeSpec& f : field.floes) {
      if (f.velocity_mps.isZero()) f.velocity_mps = s.fluid.ice_initial_velocity_mps;
    }
    // Generated fields enter the world in Z order (neighbours in space near in memory, see
    // icefield/spatial_order.hpp); a floe file keeps its own order, so its floes keep their indices.
    if (s.ice_field.kind != IceFieldSpec::Kind::File) icefield::sortSpatially(field.floes, field.nominal_size_m);
    w.floes.append(field.floes, 0.0);
    for (LevelIce& li : field.level_ice) {
      RigidBody b;
      b.name = "level_ice_" + std::to_string(w.level_ice.size());
      b.role = BodyRole::LevelIce;
      b.motion = MotionType::Static;
      w.bodies.push_back(std::move(b));
      li.body = w.bodies.size() - 1;
      w.level_ice.push_back(std::move(li));
    }
    std::ostringstream os;
    os << field.stats.floe_count << " floes, concentration " << field.stats.achieved_concentration * 100.0
       << " %, generated in " << field.stats.generation_time_s << " s";
    info.field_summary = os.str();
    info.field_concentration = field.stats.achieved_concentration;
    info.field_generation_s = field.stats.generation_time_s;
  }
  return w;
}

}  // namespace icetank
