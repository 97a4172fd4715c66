#pragma once
// The solver's own copy of the bodies it touches: one flat index space for the floes in contact and the rigid
// bodies, with the world-frame inverse inertia precomputed once per step (Metrikin Sec. 5.4:
// I_i = R I_body R^T, so I_i^-1 = R diag(inv_I_body) R^T). Gathered at the start of the solve, scattered back
// at its end.
//
// Only floes that appear in a contact (or a joint) are gathered: in a field of 10^6 floes most touch nothing
// in a given step, and a solver that copies every body (as Bullet does) pays for all of them in time and in
// memory. Index space: the k-th active floe (ascending floe index) -> k; rigid body j -> floes + j;
// mass-splitting copies of the vessel follow after (floes + rigid + k). Static and kinematic bodies carry zero
// inverse mass and `dynamic == 0`; the solve never writes to them, so many constraints of one colour may read
// the same wall or carriage at once.
#include "collision/contacts.hpp"
#include "kernels/buffer.hpp"
#include "kernels/world/world.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace icetank::solver_detail {

using SymBuffer = Kokkos::View<double* [6]>;   // symmetric 3x3 per item: xx, yy, zz, xy, xz, yz

struct SolverBodies {
  Vec3Buffer x_m{"solver.body.x_m", 0};                 // centre of mass, world
  Vec3Buffer v_mps{"solver.body.v_mps", 0};             // linear velocity, world
  Vec3Buffer w_radps{"solver.body.w_radps", 0};         // angular velocity, world
  Buffer<double> inv_mass_perkg{"solver.body.inv_mass_perkg", 0};
  SymBuffer inv_inertia_perkgm2{"solver.body.inv_inertia_perkgm2", 0};   // world frame
  Buffer<std::uint8_t> dynamic{"solver.body.dynamic", 0};               // 1: takes impulses
  // This step's external-load part of the velocities, dt f / m and dt I^-1 tau: the velocity at the start of
  // the step is v - dv_load (friction's stick test, Sec. 5.4).
  Vec3Buffer dv_load_mps{"solver.body.dv_load_mps", 0};
  Vec3Buffer dw_load_radps{"solver.body.dw_load_radps", 0};
  Buffer<std::uint32_t> floe_index{"solver.body.floe_index", 0};   // active floe k -> its floe index
  Buffer<std::int32_t> floe_slot{"solver.body.floe_slot", 0};      // per world floe: its k (valid if active)
  std::int64_t floes = 0;    // active floes: the floes of this step's contacts and joints
  std::int64_t rigid = 0;    // rigid body count
  std::int64_t copies = 0;   // mass-splitting copies of the vessel after the real bodies

  std::int64_t size() const { return floes + rigid + copies; }
  // Solver index of a body handle (floe or rigid, see kernels/world/world.hpp); a floe handle must belong to
  // an active floe (one named by the contacts or joint handles given to gather()).
  std::int64_t indexOf(BodyHandle h) const {
    return isRigid(h) ? floes + static_cast<std::int64_t>(handleIndex(h)) : static_cast<std::int64_t>(floe_slot(h));
  }
  std::int64_t copyIndex(std::int64_t k) const { return floes + rigid + k; }

  // Finds the active floes (those of `contacts` and of `joint_bodies`), then copies pose, velocities and
  // inverse mass properties of them and of every rigid body out of the world (floes in parallel); dt_s turns
  // the accumulated loads (force_N, torque_Nm) into dv_load, dw_load.
  void gather(const World& world, const ContactBuffers& contacts, const std::vector<BodyHandle>& joint_bodies,
              double dt_s);
  // Appends `k` copies of body `of` whose inverse mass and inertia are k times the body's (mass splitting,
  // Tonge et al. 2012): each copy carries 1/k of the mass, so averaging their velocities is exact.
  void makeCopies(std::int64_t of, std::int64_t k);
  // Grows every per-body column to at least n rows (keeps contents; no reallocation once sizes settle).
  void growRows(std::int64_t n);
  // Averages the copies' velocities (in v, w: the real or the pseudo velocities) into body `of` and resets
  // every copy to the average.
  void averageCopies(std::int64_t of, const Vec3Buffer& v, const Vec3Buffer& w) const;
  // Writes the velocities of the dynamic bodies back into the world.
  void scatterVelocities(World& world) const;

 private:
  // Active-floe compaction: first k of each block of floes (+1 total); a View, so the count and fill bodies
  // hold it by value. Grown geometrically, so a settled field does not reallocate.
  Buffer<std::int64_t> block_offset_{"solver.active.block_offset", 0};
};

// y = S a for a symmetric matrix stored as (xx, yy, zz, xy, xz, yz) in row i of S.
template <class V>
ICETANK_KERNEL inline Eigen::Vector3d symMul(const V& s, std::int64_t i, const Eigen::Vector3d& a) {
  return {s(i, 0) * a.x() + s(i, 3) * a.y() + s(i, 4) * a.z(),
          s(i, 3) * a.x() + s(i, 1) * a.y() + s(i, 5) * a.z(),
          s(i, 4) * a.x() + s(i, 5) * a.y() + s(i, 2) * a.z()};
}

// Adds a.x(), ... to row i of a Vec3 view.
template <class V>
ICETANK_KERNEL inline void add3(const V& v, std::int64_t i, const Eigen::Vector3d& a) {
  v(i, 0) += a.x();
  v(i, 1) += a.y();
  v(i, 2) += a.z();
}

}  // namespace icetank::solver_detail
