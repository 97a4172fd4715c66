#pragma once
// Everything that is simulated: floes (SoA), rigid bodies (vessel, carriage, walls, level ice) and the
// environment they share. Stage functions take a World& and change only what their stage owns.
#include "kernels/kernel.hpp"
#include "kernels/world/floes.hpp"
#include "kernels/world/rigid_body.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace icetank {

// A body as the contact pipeline names it: floes by their current index, rigid bodies by their index in
// World::bodies with the top bit set. Contacts are rebuilt every step, so indices never go stale; warm
// starting matches contacts by stable floe id and feature id instead.
using BodyHandle = std::uint32_t;
inline constexpr BodyHandle kRigidBit = 0x80000000u;
ICETANK_KERNEL inline constexpr BodyHandle floeHandle(std::int64_t i) { return static_cast<BodyHandle>(i); }
ICETANK_KERNEL inline constexpr BodyHandle rigidHandle(std::size_t i) { return kRigidBit | static_cast<BodyHandle>(i); }
ICETANK_KERNEL inline constexpr bool isRigid(BodyHandle h) { return (h & kRigidBit) != 0; }
ICETANK_KERNEL inline constexpr std::uint32_t handleIndex(BodyHandle h) { return h & ~kRigidBit; }

enum class AngularDragModel : std::uint8_t { Catto, Viscous };   // Sec. 5.3.1, the two options

// Fluid and gravity (Sec. 4, 5.3). The water plane is z = 0; the current is uniform (it may turn in time,
// see the drift settings of the scenario, which update current_mps before each step).
struct Environment {
  Eigen::Vector3d gravity_mps2{0, 0, -9.81};
  double water_density_kgpm3 = 1025;
  double form_drag_coefficient = 0.85;       // C_d (Hunke & Comeau 2011 water form drag)
  double skin_drag_coefficient = 5e-4;       // C_s
  double angular_drag_coefficient = 0.1;     // C_a: [1/s] for Catto, non-dimensional for Viscous
  AngularDragModel angular_drag_model = AngularDragModel::Viscous;
  Eigen::Vector3d current_mps = Eigen::Vector3d::Zero();
};

// Ice material constants shared by many floes (per-floe strengths live in the floe buffers).
struct IceMaterial {
  double density_kgpm3 = 900;
  double youngs_modulus_Pa = 5e9;
  double poisson_ratio = 0.3;
};

// Mechanical contact properties of one pair of surface kinds (Sec. 4: ice-ice, ice-structure, ice-boundary).
struct ContactProperties {
  double static_friction = 0.1;    // mu_s, used while sticking
  double kinetic_friction = 0.1;   // mu_k, used while sliding
  double restitution = 0.0;        // e
};
enum class ContactPair : std::uint8_t { IceIce = 0, IceStructure = 1, IceBoundary = 2 };

struct World {
  FloeBuffers floes;
  std::vector<RigidBody> bodies;
  std::vector<LevelIce> level_ice;
  int vessel = -1;     // index into bodies, -1 when there is none
  int carriage = -1;   // kinematic towing carriage, -1 when not towing
  Environment env;
  std::vector<IceMaterial> ice_materials = std::vector<IceMaterial>(1);   // one default material
  ContactProperties contact[3];   // indexed by ContactPair
  double time_s = 0;
  std::int64_t step = 0;

  RigidBody* vesselBody() { return vessel >= 0 ? &bodies[static_cast<std::size_t>(vessel)] : nullptr; }
};

}  // namespace icetank
