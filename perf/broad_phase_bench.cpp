// Broad-phase benchmark: makeBenchmarkField(50000, 0.75, 5, 20, 1.0) with the box vessel pushing into it.
// Prints one machine-readable line per thread count, and the brute-force all-pairs baseline (one run, one
// thread) with the speed-up ratio and a check that both give the same pairs. Then the enlarged boxes
// (docs/collision.md) on a drifting field: every floe moves 5 mm per call (0.5 m/s at dt 0.01 s), and two
// broad phases find its pairs in turn at 2 threads, margin 0 (every floe re-boxed and re-queried every call,
// the broad phase before the margin) and the scenario default; their time ratio, and a check that the
// margin's pairs hold every margin-0 pair.
//   broad_phase_bench [--floes N] [--steps S] [--no-baseline]
#include "collision/broad_phase.hpp"
#include "kernels/random.hpp"
#include "kernels/runtime.hpp"
#include "scenarios/bench/bench_scenes.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace icetank;

namespace {

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::uint64_t hashPairs(const std::vector<BodyPair>& pairs) {
  std::uint64_t h = 0x243F6A8885A308D3ull;
  for (const BodyPair& p : pairs) h = mix64(h ^ (static_cast<std::uint64_t>(p.a) << 32 | p.b));
  return h;
}

// Every floe against every floe and every rigid piece: the O(N^2) baseline.
std::vector<BodyPair> bruteForce(const World& w) {
  std::vector<BodyPair> out;
  const std::int64_t n = w.floes.size();
  const auto lo = w.floes.aabb_min_m;
  const auto hi = w.floes.aabb_max_m;
  const auto overlap = [](const double* alo, const double* ahi, const double* blo, const double* bhi) {
    return alo[0] <= bhi[0] && blo[0] <= ahi[0] && alo[1] <= bhi[1] && blo[1] <= ahi[1] && alo[2] <= bhi[2] && blo[2] <= ahi[2];
  };
  for (std::int64_t i = 0; i < n; ++i)
    for (std::int64_t j = i + 1; j < n; ++j)
      if (overlap(&lo(i, 0), &hi(i, 0), &lo(j, 0), &hi(j, 0))) out.push_back({floeHandle(i), floeHandle(j)});
  for (std::size_t r = 0; r < w.bodies.size(); ++r)
    for (std::int64_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < rigidPieceCount(w, r); ++k) {
        const PieceAabb b = rigidPieceAabb(w, r, k);
        if (overlap(&lo(i, 0), &hi(i, 0), b.min_m.data(), b.max_m.data())) {
          out.push_back({floeHandle(i), rigidHandle(r)});
          break;
        }
      }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t floes = 50000;
  int steps = 20;
  bool baseline = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--floes" && i + 1 < argc) floes = std::atoll(argv[++i]);
    else if (a == "--steps" && i + 1 < argc) steps = std::atoi(argv[++i]);
    else if (a == "--no-baseline") baseline = false;
  }
  Runtime runtime(1);
  const double t_build = nowSeconds();
  World world = makeBenchmarkField(floes, 0.75, 5, 20, 1.0, 1);
  addBoxVessel(world, 1.0, 10.0);
  std::printf("scene floes=%lld concentration=%.3f build_s=%.2f world_bytes_per_floe=%.0f\n",
              static_cast<long long>(world.floes.size()), floeConcentration(world), nowSeconds() - t_build,
              world.floes.bytesPerFloe());

  std::vector<BodyPair> pairs;
  double ms_1 = 0;
  std::uint64_t hash_1 = 0;
  for (int threads : {1, 2}) {
    runtime.setThreads(threads);
    BroadPhase bp;
    bp.findPairs(world, pairs);   // warm-up: buffers reach their size
    const double t0 = nowSeconds();
    for (int s = 0; s < steps; ++s) bp.findPairs(world, pairs);
    const double ms = 1e3 * (nowSeconds() - t0) / steps;
    const std::uint64_t h = hashPairs(pairs);
    if (threads == 1) ms_1 = ms, hash_1 = h;
    std::printf("stage=broad_phase floes=%lld threads=%d steps=%d ms_per_step=%.3f floes_steps_per_s=%.3e "
                "bytes_per_floe=%.1f pairs=%zu cell_m=%.2f big_floes=%lld speedup_vs_1=%.2f same_as_1=%d hash=0x%016llx\n",
                static_cast<long long>(floes), threads, steps, ms, static_cast<double>(floes) * 1e3 / ms, bp.bytesPerFloe(),
                pairs.size(), bp.cellSize_m(), static_cast<long long>(bp.bigFloeCount()), ms_1 / ms, h == hash_1 ? 1 : 0,
                static_cast<unsigned long long>(h));
  }
  if (baseline) {
    runtime.setThreads(1);
    const double t0 = nowSeconds();
    const std::vector<BodyPair> brute = bruteForce(world);
    const double ms = 1e3 * (nowSeconds() - t0);
    std::printf("stage=broad_phase_baseline kind=brute_force_all_pairs floes=%lld threads=1 ms_per_step=%.1f "
                "ratio_to_grid_1_thread=%.1f same_pairs=%d hash=0x%016llx\n",
                static_cast<long long>(floes), ms, ms / ms_1, brute == pairs ? 1 : 0,
                static_cast<unsigned long long>(hashPairs(brute)));
  }
  {
    runtime.setThreads(2);
    BroadPhase plain, kept(BroadPhase::optionsFrom(SimulationSettings{}));
    std::vector<BodyPair> plain_pairs, kept_pairs;
    plain.findPairs(world, plain_pairs);   // warm-up: buffers reach their size
    kept.findPairs(world, kept_pairs);
    double plain_s = 0, kept_s = 0;
    std::int64_t refreshed = 0, rebuilds = 0;
    bool subset = true;
    for (int s = 0; s < steps; ++s) {
      for (std::int64_t i = 0; i < world.floes.size(); ++i) world.floes.position_m(i, 0) += 0.005;
      double t0 = nowSeconds();
      plain.findPairs(world, plain_pairs);
      plain_s += nowSeconds() - t0;
      t0 = nowSeconds();
      kept.findPairs(world, kept_pairs);
      kept_s += nowSeconds() - t0;
      refreshed += kept.refreshedFloes();
      rebuilds += kept.rebuiltAll() ? 1 : 0;
      subset = subset && std::includes(kept_pairs.begin(), kept_pairs.end(), plain_pairs.begin(), plain_pairs.end());
    }
    std::printf("stage=broad_phase_drifting floes=%lld threads=2 steps=%d margin_m=%.4f ms_margin_0=%.3f ms_margin=%.3f "
                "ratio=%.2f pairs_margin_0=%zu pairs_margin=%zu refreshed_share=%.3f full_rebuilds=%lld holds_all_pairs=%d\n",
                static_cast<long long>(floes), steps, kept.boxGrowth_m(), 1e3 * plain_s / steps, 1e3 * kept_s / steps,
                plain_s / kept_s, plain_pairs.size(), kept_pairs.size(),
                static_cast<double>(refreshed) / static_cast<double>(steps * world.floes.size()),
                static_cast<long long>(rebuilds), subset ? 1 : 0);
  }
  return 0;
}
