#pragma once
// Flat buffers for structure-of-arrays state: Kokkos Views in the default memory space (host memory with
// Debian's Serial Kokkos; device memory in a CUDA build), plus helpers to move 3-vectors in and out.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Kokkos_Core.hpp>

#include "kernels/kernel.hpp"

#include <cstdint>

namespace icetank {

template <class T>
using Buffer = Kokkos::View<T*>;
using Vec2Buffer = Kokkos::View<double* [2]>;   // x, y per item
using Vec3Buffer = Kokkos::View<double* [3]>;   // x, y, z per item
using QuatBuffer = Kokkos::View<double* [4]>;   // x, y, z, w per item (the paper's order, Sec. 4.1)

// Grows a View (host side, between kernels) to at least n rows, with half as much again as headroom: a
// buffer that tracks a count changing from step to step settles after a few steps and then never reallocates.
template <class V>
void growWithHeadroom(V& v, std::int64_t n) {
  if (static_cast<std::int64_t>(v.extent(0)) < n) Kokkos::resize(v, static_cast<std::size_t>(n + n / 2 + 16));
}

template <class V>
ICETANK_KERNEL inline Eigen::Vector3d load3(const V& v, std::int64_t i) {
  return {v(i, 0), v(i, 1), v(i, 2)};
}
template <class V>
ICETANK_KERNEL inline void store3(const V& v, std::int64_t i, const Eigen::Vector3d& x) {
  v(i, 0) = x.x();
  v(i, 1) = x.y();
  v(i, 2) = x.z();
}
template <class V>
ICETANK_KERNEL inline Eigen::Vector2d load2(const V& v, std::int64_t i) {
  return {v(i, 0), v(i, 1)};
}
template <class V>
ICETANK_KERNEL inline Eigen::Quaterniond loadQuat(const V& q, std::int64_t i) {
  return Eigen::Quaterniond(q(i, 3), q(i, 0), q(i, 1), q(i, 2));   // Eigen's constructor takes w first
}
template <class V>
ICETANK_KERNEL inline void storeQuat(const V& q, std::int64_t i, const Eigen::Quaterniond& x) {
  q(i, 0) = x.x();
  q(i, 1) = x.y();
  q(i, 2) = x.z();
  q(i, 3) = x.w();
}

// Fixed-capacity output slots: the count -> scan -> fill idiom (docs/architecture.md, "Parallelism") without a
// second pass over expensive work. Each block of a kernel writes its output into its own row of a
// preallocated View (blocks x capacity), counts on past the row's end without writing, and a block whose
// count exceeds the capacity runs again after the host grows the rows between launches; an exclusive scan of
// the counts then places the blocks and a parallel copy compacts them. This returns the row capacity for the
// next launch from the one held (`have`, 0 before the first), the largest block count of the last launch and
// a guess for the first launch: the rows grow only when a launch overflows (grownSlotCapacity, then the
// overflowed blocks re-run: rare, amortised over the steps a field takes to grow by a quarter), and shrink
// only when more than 4 times too large (a thinned field). Growing ahead of an overflow would reallocate
// whenever a count crept up, the overflow it avoids costs only its own blocks' re-run. A settled field
// therefore neither overflows nor reallocates.
inline std::int64_t nextSlotCapacity(std::int64_t have, std::int64_t last_max, std::int64_t first_guess,
                                     std::int64_t slack) {
  if (have == 0) return first_guess + slack;
  const std::int64_t wanted = last_max + last_max / 4 + slack;
  return have > 4 * wanted ? wanted : have;
}
// Capacity after a launch in which some block counted `max_count` items: enough for it, plus the margin.
inline std::int64_t grownSlotCapacity(std::int64_t max_count, std::int64_t slack) {
  return max_count + max_count / 4 + slack;
}

}  // namespace icetank
