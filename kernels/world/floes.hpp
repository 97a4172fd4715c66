#pragma once
// Ice floes as structure-of-arrays (docs/architecture.md, "Data layout").
//
// Hot part: what every step touches (pose, velocity, inverse mass and inertia, AABB, accumulated load).
// Cold part: shape and material (polygon outline in one flat buffer with offsets, convex pieces of concave
// floes, thickness, area, strengths, flags, stable id, parent id, birth time).
//
// Body frame of a floe: origin at the centroid of the prism (mid-thickness), z up, x/y along the principal
// axes of the waterplane polygon, so the inertia tensor is diagonal and constant. Polygons are stored in that
// frame, counter-clockwise. A convex floe has no pieces (its outline is its one convex piece); a concave floe
// lists its convex pieces, which belong to the one body.
//
// Floes are added and removed only in batches (applyBatch): removals and appends of one step happen in one
// compaction pass in a fixed order, and stable ids survive it.
#include "kernels/buffer.hpp"
#include "kernels/state_stream.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace icetank {

using FloeId = std::uint64_t;
inline constexpr FloeId kNoParent = ~FloeId(0);

// Bits of FloeBuffers::flags.
enum FloeFlags : std::uint32_t {
  kFloeBreakable = 1u << 0,   // waterplane area above L_breakable * h^2 (Sec. 5.2); may crush and fracture
  kFloeConcave = 1u << 1,     // has convex pieces in the piece buffers
  kFloeFromLevelIce = 1u << 2 // broken off the level ice sheet
};

// One floe to be appended: its outline in the *world* xy plane (counter-clockwise), thickness and state.
// Mass properties and the body frame are derived on append (closed form for the extruded polygon).
struct FloeSpec {
  std::vector<Eigen::Vector2d> outline_world_m;                 // CCW, at least 3 vertices
  std::vector<std::vector<Eigen::Vector2d>> convex_pieces_world_m;  // empty when the outline is convex
  double thickness_m = 1.0;
  double density_kgpm3 = 900.0;
  double sigma_f_Pa = 5e5;      // flexural strength
  double sigma_c_Pa = 2e6;      // compressive strength
  std::uint16_t material = 0;   // index into World::ice_materials
  std::uint32_t flags = 0;
  double center_z_m = 0.0;      // height of the prism centre; the field generators put it at equilibrium
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
  FloeId parent_id = kNoParent;
  std::uint16_t generation = 0; // fracture generation: 0 for original floes, parent's + 1 for children
};

// A batch of changes to the floe buffers, applied in one pass.
struct FloeBatch {
  std::vector<std::int64_t> remove_indices;   // current indices of floes to delete (any order, no duplicates)
  std::vector<FloeSpec> append;               // new floes, appended in this order
  bool empty() const { return remove_indices.empty() && append.empty(); }
};

struct FloeBuffers {
  // ---- hot ----
  Vec3Buffer position_m{"floe.position_m", 0};           // centre of mass, world frame
  QuatBuffer orientation{"floe.orientation", 0};          // body -> world, unit quaternion (x, y, z, w)
  Vec3Buffer velocity_mps{"floe.velocity_mps", 0};        // world frame
  Vec3Buffer angular_velocity_radps{"floe.angular_velocity_radps", 0};  // world frame
  Buffer<double> inv_mass_perkg{"floe.inv_mass_perkg", 0};
  Vec3Buffer inv_inertia_body_perkgm2{"floe.inv_inertia_body_perkgm2", 0};  // principal, body frame
  // AABB as of the last updateAabbs() (applyBatch calls it): set-up and tools read it; the time step does
  // not refresh it, the broad phase keeps its own enlarged boxes (collision/broad_phase.hpp).
  Vec3Buffer aabb_min_m{"floe.aabb_min_m", 0};
  Vec3Buffer aabb_max_m{"floe.aabb_max_m", 0};
  Vec3Buffer force_N{"floe.force_N", 0};                  // external load accumulated this step, world frame
  Vec3Buffer torque_Nm{"floe.torque_Nm", 0};
  // ---- cold ----
  Buffer<std::uint32_t> vertex_offset{"floe.vertex_offset", 1};   // n+1 entries into vertices_m
  Vec2Buffer vertices_m{"floe.vertices_m", 0};                    // outline, body frame, CCW
  Buffer<std::uint32_t> piece_offset{"floe.piece_offset", 1};     // n+1 entries into piece_vertex_offset
  Buffer<std::uint32_t> piece_vertex_offset{"floe.piece_vertex_offset", 1};  // pieces+1 into piece_vertices_m
  Vec2Buffer piece_vertices_m{"floe.piece_vertices_m", 0};        // convex pieces, body frame, CCW
  Buffer<double> thickness_m{"floe.thickness_m", 0};
  Buffer<double> area_m2{"floe.area_m2", 0};
  Buffer<double> mass_kg{"floe.mass_kg", 0};
  Buffer<double> sigma_f_Pa{"floe.sigma_f_Pa", 0};
  Buffer<double> sigma_c_Pa{"floe.sigma_c_Pa", 0};
  Buffer<double> bounding_radius_m{"floe.bounding_radius_m", 0};  // of the prism about its centre
  // Pose-independent outline moments for the fluid loads' closed form (kernels/detail/floating_prism.hpp),
  // body frame: [0] ∫x² dA [m^4], [1] ∫y² dA [m^4], [2] perimeter [m], [3] ∮x ds, [4] ∮y ds [m^2],
  // [5] l_avg = (dx + dy + h) / 3 of the body-frame box [m] (Sec. 5.3.1). ∫x, ∫y, ∫xy vanish in this frame.
  Kokkos::View<double* [6]> waterplane_moments{"floe.waterplane_moments", 0};
  Buffer<std::uint16_t> material{"floe.material", 0};
  Buffer<std::uint16_t> generation{"floe.generation", 0};
  Buffer<std::uint32_t> flags{"floe.flags", 0};
  Buffer<FloeId> id{"floe.id", 0};
  Buffer<FloeId> parent_id{"floe.parent_id", 0};
  Buffer<double> birth_time_s{"floe.birth_time_s", 0};

  std::int64_t size() const { return count_; }
  std::int64_t capacity() const { return static_cast<std::int64_t>(id.extent(0)); }
  FloeId nextId() const { return next_id_; }

  // Removes and appends in one pass: survivors keep their relative order, then the new floes follow in the
  // batch's order. New floes get ids nextId(), nextId()+1, ... Returns the number of floes afterwards.
  std::int64_t applyBatch(const FloeBatch& batch, double time_s);

  // Capacity for n_floes floes with n_vertices outline vertices in all, so that set-up code appending a
  // large field in slices neither reallocates nor over-allocates (never shrinks).
  void reserve(std::int64_t n_floes, std::int64_t n_vertices);
  // Convenience for set-up code: appends floes (a batch with no removals).
  std::int64_t append(const std::vector<FloeSpec>& specs, double time_s = 0.0);

  // Outline vertex count and the world position of vertex k of floe i.
  std::uint32_t vertexCount(std::int64_t i) const { return vertex_offset(i + 1) - vertex_offset(i); }
  Eigen::Vector2d vertexBody(std::int64_t i, std::uint32_t k) const {
    return load2(vertices_m, vertex_offset(i) + k);
  }
  std::vector<Eigen::Vector2d> outlineWorld(std::int64_t i) const;   // xy of the top-view outline, CCW

  // Recomputes the AABBs of all floes from pose and shape (a parallel kernel). Set-up calls it; the time step
  // does not: the broad phase keeps its own enlarged boxes (collision/broad_phase.hpp).
  void updateAabbs();

  // Changes whenever the set of floes or their shapes change (applyBatch, append, loadState), and differs
  // between any two FloeBuffers of the process: a cache keyed by floe index (the broad phase's boxes and
  // pairs) is valid only while the stamp it was built for holds. Poses are not covered: they change every step.
  std::uint64_t layoutStamp() const { return layout_stamp_; }

  // Bytes of all buffers per floe currently held (for the performance figures).
  double bytesPerFloe() const;

  // Checkpoints (kernels/state_stream.hpp): every column of every floe, the outline and piece buffers and
  // the next id, bit for bit. loadState replaces the whole content; a stream that does not hold a
  // consistent set of floes is a StateStreamError.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

 private:
  void reserveFloes(std::int64_t n);
  std::int64_t count_ = 0;
  FloeId next_id_ = 0;
  std::uint64_t layout_stamp_ = 0;   // newLayoutStamp() at every change of the floe set
};

// The AABB of a floe (the prism of its outline, body frame vertices [begin, end) of `verts`, thickness h)
// at pose (q, c): the corners are v +- half_z for every outline vertex v, so the outline is bounded in the
// mid plane and widened by |half_z| per axis (min(v - z, v + z) = v - |z|).
template <class Vertices>
ICETANK_KERNEL inline void floeAabb(const Eigen::Quaterniond& q, const Eigen::Vector3d& c, double thickness_m,
                                    const Vertices& verts, std::uint32_t begin, std::uint32_t end,
                                    Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d half_z = (R.col(2) * (0.5 * thickness_m)).cwiseAbs();
  const Eigen::Vector3d ex = R.col(0), ey = R.col(1);
  Eigen::Vector3d mn = Eigen::Vector3d::Constant(1e300), mx = Eigen::Vector3d::Constant(-1e300);
  for (std::uint32_t k = begin; k < end; ++k) {
    const Eigen::Vector3d v = ex * verts(k, 0) + ey * verts(k, 1);
    mn = mn.cwiseMin(v);
    mx = mx.cwiseMax(v);
  }
  lo = c + mn - half_z;
  hi = c + mx + half_z;
}

}  // namespace icetank
