// Benchmark of the fluid stage (Metrikin Sec. 5.3.1): the fused gravity + fluid kernel over 10^5 floes at 1
// and 2 threads, by the face clip and by the floating-prism closed form (ratios against the 1-thread run and
// against the clip, in the same process; the hashes differ by round-off only), and the mesh fluid load of a
// ship hull. Prints one machine-readable line per measurement.
#include "kernels/dynamics/fluid_forces.hpp"
#include "kernels/random.hpp"
#include "kernels/runtime.hpp"
#include "scenarios/scene/hulls.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

using namespace icetank;

namespace {

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// FNV-1a over the bits of the accumulated loads: equal hashes mean bitwise-equal results.
std::uint64_t hashLoads(const FloeBuffers& f) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::int64_t i = 0; i < f.size(); ++i)
    for (int c = 0; c < 3; ++c)
      for (double v : {f.force_N(i, c), f.torque_Nm(i, c)}) {
        std::uint64_t b;
        std::memcpy(&b, &v, sizeof b);
        h = (h ^ b) * 1099511628211ull;
      }
  return h;
}

FloeBuffers makeField(int n) {
  std::vector<FloeSpec> specs;
  specs.reserve(static_cast<std::size_t>(n));
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  for (int i = 0; i < n; ++i) {
    CounterRng rng(11, RandomStream::IceField, 0, static_cast<std::uint64_t>(i));
    FloeSpec s;
    const int nv = rng.integer(4, 8);
    const double r = rng.uniform(1, 4);
    const Eigen::Vector2d c(10.0 * (i % side), 10.0 * (i / side));
    for (int k = 0; k < nv; ++k) {
      const double t = 2 * M_PI * (k + 0.3 * rng.uniform()) / nv;
      s.outline_world_m.push_back(c + r * Eigen::Vector2d(std::cos(t), std::sin(t)));
    }
    s.thickness_m = rng.uniform(0.3, 1.2);
    s.center_z_m = 0.5 * s.thickness_m - s.thickness_m * 900.0 / 1025.0 + rng.uniform(-0.02, 0.02);
    s.velocity_mps = Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0);
    s.angular_velocity_radps = Eigen::Vector3d(0.02 * rng.uniform(-1, 1), 0.02 * rng.uniform(-1, 1), rng.uniform(-0.2, 0.2));
    specs.push_back(s);
  }
  FloeBuffers f;
  f.append(specs);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 100000, reps = 20;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--floes")) n = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--reps")) reps = std::atoi(argv[++i]);
  }
  Runtime runtime(1);
  FloeBuffers floes = makeField(n);
  Environment env;
  env.current_mps = Eigen::Vector3d(0.2, 0.1, 0);
  const std::vector<IceMaterial> materials{IceMaterial{}};
  // Baseline in the same process: the general face clip (PrismFluidPath::AlwaysClip) against the default
  // closed form for floating floes, at 1 and 2 threads.
  double baseline_ms = 0;
  double clip_ms[3] = {0, 0, 0};
  for (const PrismFluidPath path : {PrismFluidPath::AlwaysClip, PrismFluidPath::ClosedFormWhenFloating}) {
    for (int threads : {1, 2}) {
      runtime.setThreads(threads);
      applyFloeGravityAndFluid(floes, env, materials, 0.0, path);   // warm-up
      double best = 1e300;
      std::uint64_t hash = 0;
      for (int r = 0; r < reps; ++r) {
        for (std::int64_t i = 0; i < floes.size(); ++i)
          for (int c = 0; c < 3; ++c) floes.force_N(i, c) = floes.torque_Nm(i, c) = 0;
        const double t0 = nowSeconds();
        applyFloeGravityAndFluid(floes, env, materials, 0.0, path);
        best = std::min(best, nowSeconds() - t0);
        hash = hashLoads(floes);
      }
      const double ms = 1e3 * best;
      const bool clip = path == PrismFluidPath::AlwaysClip;
      if (threads == 1) baseline_ms = ms;
      if (clip) clip_ms[threads] = ms;
      std::printf("stage=fluid_floes path=%s floes=%d threads=%d ms_per_step=%.3f floes_steps_per_s=%.3g "
                  "bytes_per_floe=%.0f speedup_vs_1_thread=%.2f speedup_vs_clip=%.2f hash=0x%016llx\n",
                  clip ? "clip" : "closed_form", n, threads, ms, n / best, floes.bytesPerFloe(), baseline_ms / ms,
                  clip_ms[threads] / ms, static_cast<unsigned long long>(hash));
    }
  }

  const HullMeshes ship = makeShipHull(100, 20, 7, 12, 25, 30);
  const HullMeshes wigley = makeWigleyHull(100, 10, 6, 10, 80, 20, 10);
  for (const HullMeshes* h : {&ship, &wigley}) {
    RigidBody body;
    body.fluid_mesh = std::make_shared<TriangleMesh>(h->fluid);
    body.fluid_mesh_volume_m3 = h->fluid_volume_m3;
    body.fluid_mesh_avg_length_m = meshAverageLength(h->fluid);
    body.mass_kg = 1025 * h->displacement_m3;
    body.velocity_mps = Eigen::Vector3d(2, 0.1, 0);
    body.angular_velocity_radps = Eigen::Vector3d(0.01, 0.02, 0.03);
    body.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 1, 0).normalized()));
    const int calls = 2000;
    double sink = 0;
    const double t0 = nowSeconds();
    for (int k = 0; k < calls; ++k) {
      body.position_m.z() = 0.01 * (k % 7);
      sink += computeFluidLoad(body, env).force_N.z();
    }
    const double us = 1e6 * (nowSeconds() - t0) / calls;
    std::printf("stage=fluid_mesh hull=%s triangles=%zu us_per_call=%.2f triangles_per_s=%.3g checksum=%.6e\n",
                h == &ship ? "ship" : "wigley", h->fluid.triangles.size(), us, h->fluid.triangles.size() / (us * 1e-6), sink);
  }
  return 0;
}
