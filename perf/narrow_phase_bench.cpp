// Narrow-phase benchmark: the pairs of makeBenchmarkField(50000, 0.75, 5, 20, 1.0) with the box vessel,
// in two states: the field as generated (floes at rest, only the hull touches ice) and "jostled" (every floe
// moved by up to 0.4 m, so neighbours overlap and most pairs make contacts). Steady state with the
// separating-axis cache and the warm-start cache, at 1 and 2 threads, and the un-cached baseline ratio.
//   narrow_phase_bench [--floes N] [--steps S]
#include "collision/broad_phase.hpp"
#include "collision/contact_cache.hpp"
#include "collision/narrow_phase.hpp"
#include "kernels/random.hpp"
#include "kernels/runtime.hpp"
#include "scenarios/bench/bench_scenes.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace icetank;

namespace {

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

template <class V>
std::uint64_t hashColumn(std::uint64_t h, const V& v, std::int64_t n) {
  for (std::int64_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < (V::rank == 1 ? 1 : v.extent(1)); ++c) {
      std::uint64_t bits = 0;
      if constexpr (V::rank == 1) std::memcpy(&bits, &v(i), sizeof(v(i)));
      else std::memcpy(&bits, &v(i, c), sizeof(v(i, c)));
      h = mix64(h ^ bits);
    }
  return h;
}

std::uint64_t hashContacts(const ContactBuffers& c) {
  std::uint64_t h = 0x13198A2E03707344ull;
  const std::int64_t n = c.size();
  h = hashColumn(h, c.body_a, n);
  h = hashColumn(h, c.body_b, n);
  h = hashColumn(h, c.point_a_m, n);
  h = hashColumn(h, c.point_b_m, n);
  h = hashColumn(h, c.normal, n);
  h = hashColumn(h, c.depth_m, n);
  h = hashColumn(h, c.feature_id, n);
  return h;
}

double contactBytes(const ContactBuffers& c) {
  // Per row: 2 handles, 5 vectors, 5 doubles, patch, feature, 2 flags.
  const double per_row = 2 * 4 + 5 * 24 + 5 * 8 + 4 + 4 + 2;
  return per_row * static_cast<double>(c.body_a.extent(0)) + 8.0 * static_cast<double>(c.manifold_offset.extent(0));
}

void run(const char* state, const World& world, std::int64_t floes, int steps) {
  Runtime* rt = Runtime::instance();
  BroadPhase bp;
  std::vector<BodyPair> pairs;
  bp.findPairs(world, pairs);
  double ms_1 = 0;
  std::uint64_t hash_1 = 0;
  for (int threads : {1, 2}) {
    rt->setThreads(threads);
    NarrowPhase np;
    ContactCache cache;
    ContactBuffers contacts;
    np.computeContacts(world, pairs, contacts, &cache);   // warm-up: fills both caches
    cache.store(world, contacts);
    const double t0 = nowSeconds();
    for (int s = 0; s < steps; ++s) {
      np.computeContacts(world, pairs, contacts, &cache);
      cache.store(world, contacts);
    }
    const double ms = 1e3 * (nowSeconds() - t0) / steps;
    const std::uint64_t h = hashContacts(contacts);
    if (threads == 1) ms_1 = ms, hash_1 = h;
    const auto& st = np.stats();
    std::printf("stage=narrow_phase state=%s floes=%lld threads=%d steps=%d ms_per_step=%.3f floes_steps_per_s=%.3e "
                "bytes_per_floe=%.1f pairs=%zu piece_pairs=%lld contacts=%lld manifolds=%lld axis_cache_early_outs=%lld "
                "warm_started=%lld speedup_vs_1=%.2f same_as_1=%d hash=0x%016llx\n",
                state, static_cast<long long>(floes), threads, steps, ms, static_cast<double>(floes) * 1e3 / ms,
                (contactBytes(contacts) + np.bytesHeld()) / static_cast<double>(floes), pairs.size(),
                static_cast<long long>(st.piece_pairs), static_cast<long long>(st.contacts),
                static_cast<long long>(st.manifolds), static_cast<long long>(st.cache_early_outs),
                static_cast<long long>(st.warm_started), ms_1 / ms, h == hash_1 ? 1 : 0,
                static_cast<unsigned long long>(h));
  }
  // Baseline: no separating-axis cache, no prism fast path (general SAT with edge-edge axes), 1 thread.
  rt->setThreads(1);
  NarrowPhase plain(NarrowPhase::Options{false, false});
  ContactBuffers contacts;
  plain.computeContacts(world, pairs, contacts);
  const double t0 = nowSeconds();
  for (int s = 0; s < steps; ++s) plain.computeContacts(world, pairs, contacts);
  const double ms = 1e3 * (nowSeconds() - t0) / steps;
  std::printf("stage=narrow_phase_baseline state=%s kind=general_sat_uncached floes=%lld threads=1 ms_per_step=%.3f "
              "ratio_to_cached_fast_1_thread=%.2f contacts=%lld hash=0x%016llx\n",
              state, static_cast<long long>(floes), ms, ms / ms_1, static_cast<long long>(contacts.size()),
              static_cast<unsigned long long>(hashContacts(contacts)));
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t floes = 50000;
  int steps = 10;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--floes" && i + 1 < argc) floes = std::atoll(argv[++i]);
    else if (a == "--steps" && i + 1 < argc) steps = std::atoi(argv[++i]);
  }
  Runtime runtime(1);
  World world = makeBenchmarkField(floes, 0.75, 5, 20, 1.0, 1);
  addBoxVessel(world, 1.0, 10.0);
  run("at_rest", world, floes, steps);
  for (std::int64_t i = 0; i < world.floes.size(); ++i) {
    CounterRng rng(1, RandomStream::IceField, 99, static_cast<std::uint64_t>(i));
    world.floes.position_m(i, 0) += rng.uniform(-0.4, 0.4);
    world.floes.position_m(i, 1) += rng.uniform(-0.4, 0.4);
  }
  world.floes.updateAabbs();
  run("jostled", world, floes, steps);
  return 0;
}
