#pragma once
// Contact points in structure-of-arrays: the output of the narrow phase (and of the crushing constraint,
// which fills the limits and patch ids), the input of the solver, and the source of the hull-load channels.
//
// Convention: the normal points from body a to body b; depth_m > 0 means penetration. Witness points are in
// the world frame, on the surface of each body (Metrikin Sec. 5.1). A manifold is at most 4 consecutive
// points of one body pair; `manifold_offset` delimits them.
#include "kernels/buffer.hpp"
#include "kernels/world/world.hpp"

#include <cstdint>
#include <limits>

namespace icetank {

struct ContactBuffers {
  Buffer<BodyHandle> body_a{"contact.body_a", 0};
  Buffer<BodyHandle> body_b{"contact.body_b", 0};
  Vec3Buffer point_a_m{"contact.point_a_m", 0};
  Vec3Buffer point_b_m{"contact.point_b_m", 0};
  Vec3Buffer normal{"contact.normal", 0};            // unit, from a to b
  Vec3Buffer tangent1{"contact.tangent1", 0};        // unit, orthogonal to the normal
  Vec3Buffer tangent2{"contact.tangent2", 0};        // normal x tangent1
  Buffer<double> depth_m{"contact.depth_m", 0};
  // Per-contact upper limit of the normal impulse [N s] (ice crushing, Sec. 5.2.2); +inf when unlimited.
  Buffer<double> impulse_limit_Ns{"contact.impulse_limit_Ns", 0};
  Buffer<std::int32_t> patch_id{"contact.patch_id", 0};       // crushing patch, -1 for none
  Buffer<std::uint32_t> feature_id{"contact.feature_id", 0};  // stable per pair for warm starting
  Buffer<std::uint8_t> pair_kind{"contact.pair_kind", 0};     // ContactPair
  Buffer<std::uint8_t> position_correction{"contact.position_correction", 0};  // 0: split impulse disabled
  // Accumulated impulses of the last solve [N s] (warm start in, result out).
  Buffer<double> impulse_normal_Ns{"contact.impulse_normal_Ns", 0};
  Buffer<double> impulse_tangent1_Ns{"contact.impulse_tangent1_Ns", 0};
  Buffer<double> impulse_tangent2_Ns{"contact.impulse_tangent2_Ns", 0};
  // Manifold k is rows [manifold_offset(k), manifold_offset(k+1)), k < manifold_count: one convex piece
  // pair of one body pair, at most 4 rows. Filled (and grown) by the narrow phase; resize() leaves it alone.
  Buffer<std::int64_t> manifold_offset{"contact.manifold_offset", 1};
  std::int64_t manifold_count = 0;

  std::int64_t size() const { return count_; }
  // Resizes every column to n rows (keeps the first min(old, n) rows). Geometric growth: no per-step
  // reallocation once the count is stable.
  void resize(std::int64_t n);
  void clear() { count_ = 0; }

 private:
  std::int64_t count_ = 0;
};

inline constexpr double kUnlimitedImpulse = std::numeric_limits<double>::infinity();

}  // namespace icetank
