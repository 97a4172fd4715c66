// Fracture batch throughput (issue 5 "Fracture", "Deferred batches"): computeFractures over a field of
// breakable floes, each with one or two loaded crushing patches, at 1 thread and at the requested count.
//
//   fracture_bench [--floes 1000] [--repeats 3] [--threads N]
//
// Prints machine-readable lines; the baseline is the same batch at 1 thread in the same process
// (speedup_vs_1_thread), and the hash shows that both produce the same batch bit for bit.
#include "fracture/fracture.hpp"
#include "fracture/plate_formulas.hpp"
#include "io/scenario.hpp"
#include "kernels/random.hpp"
#include "kernels/runtime.hpp"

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

// Floes of 8-14 m (h = 0.5 m, R_bending ~ 3.7 m) on a grid; patches on their bottom edges with vertical loads
// between 0.3 and 4 times the bending load, so the batch mixes no fracture, splitting and bending.
void buildField(int n_floes, World& w, CrushingPatches& patches) {
  w.env.water_density_kgpm3 = 1025;
  w.ice_materials = {IceMaterial{900, 5e9, 0.3}};
  const double h = 0.5, area = 0.5;
  const PlateProperties plate = plateProperties(h, 5e9, 0.3, 1025, 9.81);
  const double p_star = 5e5 * M_PI * h * h / (6 * wedgeStressFactor(loadRadius_m(area) / characteristicLength_m(plate)));
  std::vector<FloeSpec> specs;
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n_floes))));
  for (int i = 0; i < n_floes; ++i) {
    CounterRng rng(2024, RandomStream::IceField, 0, static_cast<std::uint64_t>(i));
    const double x0 = 20.0 * (i % cols), y0 = 20.0 * (i / cols);
    const double wdt = rng.uniform(8, 14), hgt = rng.uniform(8, 14);
    FloeSpec s;
    s.outline_world_m = {{x0, y0}, {x0 + wdt, y0}, {x0 + wdt, y0 + hgt}, {x0 + 0.3 * wdt, y0 + 0.8 * hgt}, {x0, y0 + hgt}};
    s.thickness_m = h;
    s.flags = kFloeBreakable;
    s.velocity_mps = Eigen::Vector3d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), 0);
    specs.push_back(s);
  }
  w.floes.append(specs);
  for (std::int64_t f = 0; f < w.floes.size(); ++f) {
    CounterRng rng(7, RandomStream::IceField, 1, static_cast<std::uint64_t>(f));
    const Polygon2& o = specs[static_cast<std::size_t>(f)].outline_world_m;
    for (int k = 0; k < (f % 4 == 0 ? 2 : 1); ++k) {
      CrushingPatch p;
      p.ice = floeHandle(f);
      p.floe_index = f;
      p.area_m2 = area;
      p.load_point_m = Eigen::Vector3d(rng.uniform(o[0].x() + 0.5, o[1].x() - 0.5), o[0].y() + 0.3, 0);
      p.normal = Eigen::Vector3d(rng.uniform(-0.5, 0.5), -1, 1).normalized();
      const double P = rng.uniform(0.3, 4.0) * p_star;
      p.force_N = Eigen::Vector3d(0, 0.5 * P, -P);
      patches.patches.push_back(p);
    }
  }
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
  buildField(floes, w, patches);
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
