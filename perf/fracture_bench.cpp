// Fracture batch throughput (issue 5 "Fracture", "Deferred batches"): computeFractures over a field of
// breakable floes, each with one or two loaded crushing patches, at 1 thread and at the requested count.
//
//   fracture_bench [--floes 1000] [--repeats 3] [--threads N]
//
// Prints machine-readable lines; the baseline is the same batch at 1 thread in the same process
// (speedup_vs_1_thread), and the hash shows that both produce the same batch bit for bit.
#include "fracture/fracture.hpp"
#include "kernels/types/scenario.hpp"
#include "kernels/random.hpp"
#include "kernels/runtime.hpp"
#include "scenarios/bench/bench_fracture_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace icetank;

namespace {

double nowS() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::uint64_t hashResult(const FractureResult& r) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* p, std::size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  };
  for (const FloeSpec& s : r.batch.append) {
    mix(s.outline_world_m.data(), s.outline_world_m.size() * sizeof(Eigen::Vector2d));
    mix(s.velocity_mps.data(), 3 * sizeof(double));
  }
  for (const FractureEvent& e : r.events) mix(&e.parent_id, sizeof(e.parent_id));
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  int floes = 1000, repeats = 3, threads = 2;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--floes") floes = std::atoi(argv[i + 1]);
    else if (a == "--repeats") repeats = std::atoi(argv[i + 1]);
    else if (a == "--threads") threads = std::atoi(argv[i + 1]);
  }
  Runtime runtime(threads);
  World w;
  CrushingPatches patches;
  FractureBenchOptions scene;
  scene.floes = floes;
  makeFractureBenchScene(scene, w, patches);
  const FractureSettings settings = fractureSettingsFrom(IceProperties{});
  double base_ms = 0;
  for (int t : {1, threads}) {
    runtime.setThreads(t);
    double best = 1e300;
    FractureResult r;
    for (int k = 0; k < repeats; ++k) {
      const double t0 = nowS();
      r = computeFractures(w, patches, settings, 0.01, 1, 1);
      best = std::min(best, nowS() - t0);
    }
    const double ms = 1e3 * best;
    if (t == 1) base_ms = ms;
    std::printf("stage=fracture floes=%d candidates=%zu threads=%d ms_per_batch=%.3f candidates_per_s=%.4g "
                "events=%zu children=%zu speedup_vs_1_thread=%.3f hash=0x%016llx\n",
                floes, patches.patches.size(), t, ms, patches.patches.size() / best, r.events.size(),
                r.batch.append.size(), base_ms / ms, static_cast<unsigned long long>(hashResult(r)));
    if (t == threads) break;
  }
  return 0;
}
