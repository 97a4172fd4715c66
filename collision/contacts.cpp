#include "collision/contacts.hpp"

#include <algorithm>

namespace icetank {

void ContactBuffers::resize(std::int64_t n) {
  const auto cap = static_cast<std::int64_t>(body_a.extent(0));
  if (n > cap) {
    const auto new_cap = static_cast<std::size_t>(std::max<std::int64_t>(n, cap + cap / 2 + 64));
    auto grow = [&](auto& v) { Kokkos::resize(v, new_cap); };
    grow(body_a); grow(body_b); grow(point_a_m); grow(point_b_m); grow(normal); grow(tangent1); grow(tangent2);
    grow(depth_m); grow(impulse_limit_Ns); grow(patch_id); grow(feature_id); grow(pair_kind);
    grow(position_correction); grow(impulse_normal_Ns); grow(impulse_tangent1_Ns); grow(impulse_tangent2_Ns);
  }
  count_ = n;
}

}  // namespace icetank
