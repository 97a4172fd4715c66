#pragma once
// The few large bodies of a scene: the vessel, the towing carriage, the tank walls, the level ice sheet.
// They are few, so they are plain structs (array of structures); floes are the SoA bulk (floes.hpp).
#include "kernels/geometry/triangle_mesh.hpp"
#include "kernels/geometry/polygon.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace icetank {

enum class MotionType : std::uint8_t { Static, Kinematic, Dynamic };
enum class BodyRole : std::uint8_t { Vessel, Carriage, Wall, LevelIce, Other };

struct RigidBody {
  std::string name;
  BodyRole role = BodyRole::Other;
  MotionType motion = MotionType::Static;
  // State. Body frame at the centre of mass on the principal axes (Metrikin Sec. 4.1).
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();   // body -> world
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();   // world frame
  // Mass properties (zero inverse for static and kinematic bodies).
  double mass_kg = 0;
  Eigen::Vector3d inertia_body_kgm2 = Eigen::Vector3d::Zero();        // principal moments
  double inv_mass_perkg = 0;
  Eigen::Vector3d inv_inertia_body_perkgm2 = Eigen::Vector3d::Zero();
  // Loads accumulated this step (world frame, about the centre of mass).
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();
  // Geometry in the body frame. The fluid mesh (closed) gives buoyancy and drag; it may be absent.
  std::shared_ptr<const TriangleMesh> fluid_mesh;
  double fluid_mesh_volume_m3 = 0;
  double fluid_mesh_avg_length_m = 0;        // l_avg of the angular drag models (Sec. 5.3.1)
  std::vector<ConvexPolyhedron> collision_pieces;
  Eigen::Vector3d aabb_min_m = Eigen::Vector3d::Zero(), aabb_max_m = Eigen::Vector3d::Zero();

  bool isDynamic() const { return motion == MotionType::Dynamic; }
  // Sets mass and principal inertia and the inverses (zero for non-dynamic bodies).
  void setMass(double mass, const Eigen::Vector3d& principal_inertia);
  Eigen::Matrix3d invInertiaWorld() const;
  Eigen::Vector3d pointVelocity(const Eigen::Vector3d& world_point) const {
    return velocity_mps + angular_velocity_radps.cross(world_point - position_m);
  }
  void updateAabb();   // from the collision pieces at the current pose
};

// The level ice sheet: a static, breakable body whose waterplane polygon (world frame, may become concave as
// pieces break off) loses the broken pieces (Metrikin Sec. 4.3.1, 5.5.4).
struct LevelIce {
  std::size_t body = 0;                  // index into World::bodies (role LevelIce, static)
  Polygon2 outline_m;                    // world xy, counter-clockwise
  std::vector<Polygon2> convex_pieces_m; // convex decomposition of outline_m (for collision)
  double thickness_m = 0.5;
  double top_z_m = 0;                    // top face height (equilibrium: h * (1 - rho_i / rho_w))
  double sigma_f_Pa = 5e5, sigma_c_Pa = 2e6;
  std::uint16_t material = 0;
};

}  // namespace icetank
