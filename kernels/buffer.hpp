#pragma once
// Flat buffers for structure-of-arrays state: Kokkos Views in the default memory space (host memory with
// Debian's Serial Kokkos; device memory in a CUDA build), plus helpers to move 3-vectors in and out.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Kokkos_Core.hpp>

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
inline Eigen::Vector3d load3(const V& v, std::int64_t i) {
  return {v(i, 0), v(i, 1), v(i, 2)};
}
template <class V>
inline void store3(const V& v, std::int64_t i, const Eigen::Vector3d& x) {
  v(i, 0) = x.x();
  v(i, 1) = x.y();
  v(i, 2) = x.z();
}
template <class V>
inline Eigen::Vector2d load2(const V& v, std::int64_t i) {
  return {v(i, 0), v(i, 1)};
}
template <class V>
inline Eigen::Quaterniond loadQuat(const V& q, std::int64_t i) {
  return Eigen::Quaterniond(q(i, 3), q(i, 0), q(i, 1), q(i, 2));   // Eigen's constructor takes w first
}
template <class V>
inline void storeQuat(const V& q, std::int64_t i, const Eigen::Quaterniond& x) {
  q(i, 0) = x.x();
  q(i, 1) = x.y();
  q(i, 2) = x.z();
  q(i, 3) = x.w();
}

}  // namespace icetank
