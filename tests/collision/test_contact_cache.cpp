// Warm starting: after a compaction that removes floes (so that every later floe changes index) and
// appends new ones, the narrow phase finds the stored impulses of exactly the contacts whose (stable id of
// a, stable id of b, feature id) it saw before; the oracle is a std::map over those keys.
#include <catch2/catch.hpp>

#include "collision/broad_phase.hpp"
#include "collision/contact_cache.hpp"
#include "collision/narrow_phase.hpp"
#include "kernels/random.hpp"
#include "scenarios/bench/bench_scenes.hpp"

#include <map>
#include <tuple>

using namespace icetank;

namespace {

World jostledField(std::uint64_t seed, int n) {
  World w = makeBenchmarkField(n, 0.9, 2, 6, 0.5, seed);
  for (std::int64_t i = 0; i < w.floes.size(); ++i) {
    CounterRng rng(seed, RandomStream::IceField, 31, static_cast<std::uint64_t>(i));
    w.floes.position_m(i, 0) += rng.uniform(-0.4, 0.4);
    w.floes.position_m(i, 1) += rng.uniform(-0.4, 0.4);
  }
  w.floes.updateAabbs();
  addBoxVessel(w, 1.0, 4.0, {30, 8, 4});
  return w;
}

using Key = std::tuple<std::uint64_t, std::uint64_t, std::uint32_t>;

Key keyOf(const World& w, const ContactBuffers& c, std::int64_t r) {
  return {stableBodyKey(w, c.body_a(r)), stableBodyKey(w, c.body_b(r)), c.feature_id(r)};
}

}  // namespace

TEST_CASE("stable body keys are floe ids for floes and tagged indices for rigid bodies", "[collision][contact_cache]") {
  World w = makeBenchmarkField(20, 0.5, 2, 4, 0.5, 1);
  FloeBatch batch;
  batch.remove_indices = {0, 3};
  w.floes.applyBatch(batch, 0.0);
  CHECK(stableBodyKey(w, floeHandle(0)) == 1);   // floe 1 moved to index 0 and kept its id
  CHECK(stableBodyKey(w, floeHandle(2)) == 4);
  CHECK(stableBodyKey(w, rigidHandle(2)) == ((1ull << 63) | 2));
}

TEST_CASE("warm starting finds the stored impulses after a compaction that reorders the floes",
          "[collision][contact_cache]") {
  World w = jostledField(11, 800);
  BroadPhase bp;
  NarrowPhase np;
  std::vector<BodyPair> pairs;
  ContactBuffers c;
  bp.findPairs(w, pairs);
  np.computeContacts(w, pairs, c);
  REQUIRE(c.size() > 200);
  // "Solve": give every contact distinct impulses, and remember them in the oracle (first row per key).
  std::map<Key, std::array<double, 3>> oracle;
  for (std::int64_t r = 0; r < c.size(); ++r) {
    c.impulse_normal_Ns(r) = 1.0 + static_cast<double>(r);
    c.impulse_tangent1_Ns(r) = -0.5 * static_cast<double>(r);
    c.impulse_tangent2_Ns(r) = 0.25 * static_cast<double>(r);
    oracle.emplace(keyOf(w, c, r), std::array<double, 3>{c.impulse_normal_Ns(r), c.impulse_tangent1_Ns(r), c.impulse_tangent2_Ns(r)});
  }
  ContactCache cache;
  cache.store(w, c);
  CHECK(cache.size() == static_cast<std::int64_t>(oracle.size()));
  std::map<Key, std::int64_t> old_row;
  for (std::int64_t r = c.size() - 1; r >= 0; --r) old_row[keyOf(w, c, r)] = r;

  // Fracture-like compaction: remove every 7th floe and append three new floes far away.
  FloeBatch batch;
  for (std::int64_t i = 0; i < w.floes.size(); i += 7) batch.remove_indices.push_back(i);
  for (int k = 0; k < 3; ++k) {
    FloeSpec s;
    s.outline_world_m = {{-1e4 + 10.0 * k, 0}, {-1e4 + 10.0 * k + 2, 0}, {-1e4 + 10.0 * k + 1, 2}};
    s.thickness_m = 0.5;
    batch.append.push_back(s);
  }
  w.floes.applyBatch(batch, 1.0);

  bp.findPairs(w, pairs);
  ContactBuffers c2;
  np.computeContacts(w, pairs, c2, &cache);
  std::int64_t matched = 0, moved = 0, fresh = 0;
  for (std::int64_t r = 0; r < c2.size(); ++r) {
    const Key k = keyOf(w, c2, r);
    const auto it = oracle.find(k);
    if (it == oracle.end()) {
      ++fresh;
      CHECK(c2.impulse_normal_Ns(r) == 0);
      CHECK(c2.impulse_tangent1_Ns(r) == 0);
      continue;
    }
    ++matched;
    CHECK(c2.impulse_normal_Ns(r) == it->second[0]);
    CHECK(c2.impulse_tangent1_Ns(r) == it->second[1]);
    CHECK(c2.impulse_tangent2_Ns(r) == it->second[2]);
    if (old_row[k] != r) ++moved;
  }
  CHECK(np.stats().warm_started == matched);
  CHECK(matched > c2.size() / 2);   // most contacts survive the compaction...
  CHECK(moved > matched / 2);       // ... at other rows and other floe indices
}

TEST_CASE("contacts without a stored key start from zero impulses", "[collision][contact_cache]") {
  World w = jostledField(12, 200);
  BroadPhase bp;
  NarrowPhase np;
  std::vector<BodyPair> pairs;
  ContactBuffers c;
  bp.findPairs(w, pairs);
  ContactCache empty;
  np.computeContacts(w, pairs, c, &empty);
  REQUIRE(c.size() > 0);
  ContactCache::Impulses imp;
  CHECK_FALSE(empty.find(0, 1, 2, imp));
  for (std::int64_t r = 0; r < c.size(); ++r) CHECK(c.impulse_normal_Ns(r) == 0);
  CHECK(np.stats().warm_started == 0);
}
