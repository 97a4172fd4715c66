// Mesh–plane slicing benchmark (collision/hull_slicer, Metrikin Sec. 5.2.1): a ship-size Wigley hull mesh
// sliced at the top-face planes of N floes spread along both sides of its waterline, each plane slightly
// tilted. Embree point queries with the floe's footprint against the brute-force slicer (every triangle
// tested, the baseline), at 1 thread and at T threads, in one process.
//
//   slicing_bench [--floes 1000] [--nx 200] [--nz 24] [--threads 2] [--repeat 3]
//
// One line per method and thread count; hash = digest of all section points (equal at any thread count);
// ratio_brute_over_embree compares the two methods at the same thread count.
#include "collision/hull_slicer.hpp"
#include "kernels/math/orientation.hpp"
#include "kernels/parallel.hpp"
#include "kernels/runtime.hpp"
#include "tests/solver/test_crushing_meshes.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace icetank;

namespace {

struct FloeQuery {
  SlicePlane plane;
  SliceFootprint footprint;
};

std::uint64_t digest(const std::vector<HullSection>& sections) {
  std::uint64_t h = 1469598103934665603ull;
  for (const HullSection& s : sections)
    for (const auto& p : s.points_m)
      for (double x : {p.x(), p.y()}) {
        std::uint64_t b;
        std::memcpy(&b, &x, sizeof b);
        h = (h ^ b) * 1099511628211ull;
      }
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  int floes = 1000, nx = 200, nz = 24, threads = 2, repeat = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    const int v = std::atoi(argv[i + 1]);
    if (a == "--floes") floes = v;
    else if (a == "--nx") nx = v;
    else if (a == "--nz") nz = v;
    else if (a == "--threads") threads = v;
    else if (a == "--repeat") repeat = v;
    else {
      std::fprintf(stderr, "usage: slicing_bench [--floes N] [--nx N] [--nz N] [--threads T] [--repeat R]\n");
      return 2;
    }
  }
  Runtime runtime(threads);
  // 100 m x 16 m x 6 m draft Wigley hull, 2 m freeboard.
  const test::WigleyGrid g{100.0, 16.0, 8.0, -6.0, 2.0, nx, nz};
  const HullSlicer slicer(std::make_shared<const TriangleMesh>(test::makeWigleyMesh(g)));
  const Eigen::Vector3d pos(0, 0, 0);
  const Eigen::Quaterniond q = quaternionFromCardan(0.01, -0.005, 0.0);

  std::vector<FloeQuery> queries(static_cast<std::size_t>(floes));
  for (int k = 0; k < floes; ++k) {
    const double x = -48.0 + 96.0 * (k / 2) / std::max(1, floes / 2);
    const double y = (k % 2 ? 1 : -1) * 0.5 * g.B * (1 - 4 * x * x / (g.L * g.L));
    const Eigen::Vector3d top(x, y, 0.05 * std::sin(0.7 * k));
    FloeQuery& fq = queries[static_cast<std::size_t>(k)];
    fq.plane = SlicePlane::fromFrame(top, quaternionFromCardan(0.02 * std::sin(k), 0.02 * std::cos(k), 0.1 * k));
    fq.footprint = SliceFootprint{Eigen::Vector2d::Zero(), 3.0};   // a floe of ~4 m
  }
  std::vector<HullSection> out(queries.size());
  std::vector<SliceScratch> scratch(queries.size());

  const double triangles = static_cast<double>(slicer.mesh().triangles.size());
  double ms[2][2] = {{0, 0}, {0, 0}};   // [method][thread config]
  for (int t = 0; t < 2; ++t) {
    const int th = t == 0 ? 1 : threads;
    runtime.setThreads(th);
    for (int method = 0; method < 2; ++method) {
      double best = 1e300;
      for (int r = 0; r < repeat; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        parallelFor("icetank::bench::slicing", static_cast<Index>(queries.size()), [&](Index i) {
          const FloeQuery& fq = queries[static_cast<std::size_t>(i)];
          if (method == 0)
            slicer.slice(pos, q, fq.plane, fq.footprint, out[static_cast<std::size_t>(i)], scratch[static_cast<std::size_t>(i)]);
          else
            slicer.sliceBruteForce(pos, q, fq.plane, out[static_cast<std::size_t>(i)], scratch[static_cast<std::size_t>(i)]);
        });
        best = std::min(best, 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      ms[method][t] = best;
      std::size_t loops = 0, points = 0;
      for (const HullSection& s : out) {
        loops += s.loopCount();
        points += s.points_m.size();
      }
      std::printf("stage=slicing method=%s floes=%d triangles=%.0f threads=%d ms_per_step=%.3f slices_per_s=%.4g "
                  "loops=%zu points=%zu hash=0x%016llx\n",
                  method == 0 ? "embree" : "brute_force", floes, triangles, th, best,
                  1e3 * floes / best, loops, points, static_cast<unsigned long long>(digest(out)));
    }
    std::printf("stage=slicing threads=%d ratio_brute_over_embree=%.2f\n", th, ms[1][t] / ms[0][t]);
  }
  std::printf("stage=slicing method=embree speedup_%d_threads=%.2f\n", threads, ms[0][0] / ms[0][1]);
  return 0;
}
