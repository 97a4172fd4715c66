#pragma once
// The convex pieces of a body handle as narrow-phase shapes (convex_shape.hpp): a floe's outline or its
// convex pieces (kFloeConcave), a rigid body's collision pieces, a level-ice sheet's convex pieces as prisms
// of its thickness with the top at top_z_m. Also the stable key of a body for the caches: floes by their
// FloeBuffers::id (indices change with fracture), rigid bodies by index with the top bit set.
#include "collision/broad_phase.hpp"
#include "collision/detail/convex_shape.hpp"
#include "kernels/world/world.hpp"

#include <cstdint>

namespace icetank::collision_detail {

inline constexpr std::uint64_t kRigidKeyBit = 1ull << 63;

// Stable key of a body across steps and compactions (floe ids grow with index, so keys keep pair order),
// from the floe id View alone (what a kernel body holds by value).
template <class IdView>
ICETANK_KERNEL inline std::uint64_t stableKey(const IdView& floe_id, BodyHandle h) {
  return isRigid(h) ? (kRigidKeyBit | handleIndex(h)) : static_cast<std::uint64_t>(floe_id(handleIndex(h)));
}
inline std::uint64_t stableKey(const World& world, BodyHandle h) { return stableKey(world.floes.id, h); }

// Pose and piece source of one body, resolved once per pair.
struct BodyPieces {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  int count = 0;
  BodyHandle handle = 0;
  const World* world = nullptr;
  int level_ice = -1;        // index into World::level_ice for a sheet
  bool floe_pieces = false;  // a concave floe: shapes come from the piece buffers
};

inline BodyPieces bodyPieces(const World& world, BodyHandle h) {
  BodyPieces b;
  b.world = &world;
  b.handle = h;
  const std::uint32_t i = handleIndex(h);
  if (!isRigid(h)) {
    const FloeBuffers& f = world.floes;
    b.R = loadQuat(f.orientation, i).toRotationMatrix();
    b.p = load3(f.position_m, i);
    b.floe_pieces = (f.flags(i) & kFloeConcave) != 0;
    b.count = b.floe_pieces ? static_cast<int>(f.piece_offset(i + 1) - f.piece_offset(i)) : 1;
    return b;
  }
  b.level_ice = levelIceOfBody(world, i);
  if (b.level_ice >= 0) {
    const LevelIce& sheet = world.level_ice[static_cast<std::size_t>(b.level_ice)];
    b.p = Eigen::Vector3d(0, 0, sheet.top_z_m - 0.5 * sheet.thickness_m);   // pieces are world-frame polygons
    b.count = static_cast<int>(sheet.convex_pieces_m.size());
    return b;
  }
  const RigidBody& rb = world.bodies[i];
  b.R = rb.orientation.toRotationMatrix();
  b.p = rb.position_m;
  b.count = static_cast<int>(rb.collision_pieces.size());
  return b;
}

inline ConvexShape pieceShape(const BodyPieces& b, int k) {
  const World& world = *b.world;
  const std::uint32_t i = handleIndex(b.handle);
  if (!isRigid(b.handle)) {
    const FloeBuffers& f = world.floes;
    if (b.floe_pieces) {
      const std::uint32_t piece = f.piece_offset(i) + static_cast<std::uint32_t>(k);
      const std::uint32_t v0 = f.piece_vertex_offset(piece), v1 = f.piece_vertex_offset(piece + 1);
      return makePrismShape(b.R, b.p, f.piece_vertices_m.data() + 2 * v0, static_cast<int>(v1 - v0),
                            f.thickness_m(i), static_cast<std::uint32_t>(k));
    }
    const std::uint32_t v0 = f.vertex_offset(i), v1 = f.vertex_offset(i + 1);
    return makePrismShape(b.R, b.p, f.vertices_m.data() + 2 * v0, static_cast<int>(v1 - v0), f.thickness_m(i), 0);
  }
  if (b.level_ice >= 0) {
    const LevelIce& sheet = world.level_ice[static_cast<std::size_t>(b.level_ice)];
    const Polygon2& poly = sheet.convex_pieces_m[static_cast<std::size_t>(k)];
    // Eigen::Vector2d is two packed doubles, so a Polygon2 is an interleaved x, y array.
    return makePrismShape(b.R, b.p, poly.data()->data(), static_cast<int>(poly.size()), sheet.thickness_m,
                          static_cast<std::uint32_t>(k));
  }
  return makePolyhedronShape(b.R, b.p, &world.bodies[i].collision_pieces[static_cast<std::size_t>(k)],
                             static_cast<std::uint32_t>(k));
}

}  // namespace icetank::collision_detail
