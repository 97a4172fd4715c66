#include "collision/contact_cache.hpp"

#include "collision/detail/body_pieces.hpp"
#include "kernels/parallel.hpp"

#include <algorithm>

namespace icetank {

std::uint64_t stableBodyKey(const World& world, BodyHandle h) { return collision_detail::stableKey(world, h); }

namespace {
template <class E>
bool keyLess(const E& x, std::uint64_t a, std::uint64_t b, std::uint32_t f) {
  if (x.key_a != a) return x.key_a < a;
  if (x.key_b != b) return x.key_b < b;
  return x.feature < f;
}
}  // namespace

void ContactCache::store(const World& world, const ContactBuffers& contacts) {
  const Index n = contacts.size();
  entries_.resize(static_cast<std::size_t>(n));
  Entry* const e = entries_.data();
  const auto ba = contacts.body_a;
  const auto bb = contacts.body_b;
  const auto feat = contacts.feature_id;
  const auto jn = contacts.impulse_normal_Ns;
  const auto j1 = contacts.impulse_tangent1_Ns;
  const auto j2 = contacts.impulse_tangent2_Ns;
  parallelFor("icetank::contact_cache::gather", n, [&](Index i) {
    e[i] = {stableBodyKey(world, ba(i)), stableBodyKey(world, bb(i)), feat(i), i, {jn(i), j1(i), j2(i)}};
  });
  // The row breaks ties, so the order is total and the parallel sort is deterministic.
  const auto less = [](const Entry& x, const Entry& y) {
    if (x.key_a != y.key_a) return x.key_a < y.key_a;
    if (x.key_b != y.key_b) return x.key_b < y.key_b;
    if (x.feature != y.feature) return x.feature < y.feature;
    return x.row < y.row;
  };
  parallelSort("icetank::contact_cache::sort", entries_.begin(), entries_.end(), less);
  entries_.erase(std::unique(entries_.begin(), entries_.end(),
                             [](const Entry& x, const Entry& y) {
                               return x.key_a == y.key_a && x.key_b == y.key_b && x.feature == y.feature;
                             }),
                 entries_.end());
}

bool ContactCache::find(std::uint64_t key_a, std::uint64_t key_b, std::uint32_t feature_id, Impulses& out) const {
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), 0,
                                   [&](const Entry& x, int) { return keyLess(x, key_a, key_b, feature_id); });
  if (it == entries_.end() || it->key_a != key_a || it->key_b != key_b || it->feature != feature_id) return false;
  out = it->impulses;
  return true;
}

}  // namespace icetank
