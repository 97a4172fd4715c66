#include "collision/contact_cache.hpp"

#include "collision/detail/body_pieces.hpp"
#include "kernels/parallel.hpp"

#include <algorithm>

namespace icetank {

std::uint64_t stableBodyKey(const World& world, BodyHandle h) { return collision_detail::stableKey(world, h); }

void ContactCache::reserve(std::int64_t n) {
  if (static_cast<std::int64_t>(entries_.extent(0)) >= n) return;
  entries_ = Buffer<Entry>();   // free first: the old entries are not kept
  entries_ = Buffer<Entry>(Kokkos::view_alloc("icetank::contact_cache::entries", Kokkos::WithoutInitializing),
                           static_cast<std::size_t>(n + n / 2 + 16));   // geometric: settles after a few steps
}

void ContactCache::loadState(StateReader& in) {
  in.section("contact_cache");
  const std::vector<Entry> v = in.getVector<Entry>();
  reserve(static_cast<std::int64_t>(v.size()));
  size_ = static_cast<std::int64_t>(v.size());
  std::copy(v.begin(), v.end(), entries_.data());
}

void ContactCache::store(const World& world, const ContactBuffers& contacts) {
  const Index n = contacts.size();
  reserve(n);
  const auto e = entries_;
  const auto id = world.floes.id;
  const auto ba = contacts.body_a;
  const auto bb = contacts.body_b;
  const auto feat = contacts.feature_id;
  const auto jn = contacts.impulse_normal_Ns;
  const auto j1 = contacts.impulse_tangent1_Ns;
  const auto j2 = contacts.impulse_tangent2_Ns;
  // Views by value: the body reads the floe ids, not the World.
  parallelFor("icetank::contact_cache::gather", n, [=](Index i) {
    e(i) = {collision_detail::stableKey(id, ba(i)), collision_detail::stableKey(id, bb(i)), feat(i), i,
            {jn(i), j1(i), j2(i)}};
  });
  // The row breaks ties, so the order is total and the parallel sort is deterministic.
  const auto less = [](const Entry& x, const Entry& y) {
    if (x.key_a != y.key_a) return x.key_a < y.key_a;
    if (x.key_b != y.key_b) return x.key_b < y.key_b;
    if (x.feature != y.feature) return x.feature < y.feature;
    return x.row < y.row;
  };
  Entry* const first = e.data();
  parallelSort("icetank::contact_cache::sort", first, first + n, less);
  Entry* const last = std::unique(first, first + n, [](const Entry& x, const Entry& y) {
    return x.key_a == y.key_a && x.key_b == y.key_b && x.feature == y.feature;
  });
  size_ = static_cast<std::int64_t>(last - first);
}

}  // namespace icetank
