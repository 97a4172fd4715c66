// Output throughput: writing time series and floe snapshots into the HDF5 result (issue 2 "Output").
//
//   hdf5_bench [--steps 10000] [--floes 100000] [--snapshots 4] [--threads N] [--out DIR] [--keep 1]
//
// --keep 1 leaves the result in DIR (floes drift and a box vessel moves between snapshots), which makes a
// small sample file for the viewer test: hdf5_bench --steps 200 --floes 300 --snapshots 20 --out DIR --keep 1
//
// Prints machine-readable lines; the baseline is a plain fwrite of the same raw bytes in the same process
// (what an unstructured, uncompressed dump would cost), reported as ratio_vs_fwrite.
#include "io/result_writer.hpp"
#include "kernels/geometry/triangle_mesh.hpp"
#include "kernels/runtime.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace icetank;

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A hash of the snapshot data, so two runs (any thread count) can be compared for identical output.
std::uint64_t hashSnapshot(const FloeSnapshot& s) {
  std::uint64_t h = 1469598103934665603ull;
  auto mixBytes = [&](const void* p, std::size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  };
  mixBytes(s.vertices_m.data(), s.vertices_m.size() * sizeof(double));
  mixBytes(s.position_m.data(), s.position_m.size() * sizeof(double));
  mixBytes(s.id.data(), s.id.size() * sizeof(std::uint64_t));
  return h;
}

double fwriteSeconds(const std::string& path, const std::vector<char>& bytes) {
  const double t0 = now_s();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fflush(f);
  std::fclose(f);
  return now_s() - t0;
}

}  // namespace

int main(int argc, char** argv) {
  long steps = 10000, floes = 100000, snapshots = 4;
  int threads = 0;
  bool keep = false;
  std::string out = std::filesystem::temp_directory_path() / ("icetank_hdf5_bench_" + std::to_string(::getpid()));
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--steps") steps = std::atol(argv[i + 1]);
    else if (a == "--floes") floes = std::atol(argv[i + 1]);
    else if (a == "--snapshots") snapshots = std::atol(argv[i + 1]);
    else if (a == "--threads") threads = std::atoi(argv[i + 1]);
    else if (a == "--out") out = argv[i + 1];
    else if (a == "--keep") keep = std::atoi(argv[i + 1]) != 0;
  }
  Runtime runtime(threads);

  // A field of floes: a grid of slightly rotated pentagons (5 vertices each).
  World world;
  {
    std::vector<FloeSpec> specs(static_cast<std::size_t>(floes));
    const long side = static_cast<long>(std::ceil(std::sqrt(static_cast<double>(floes))));
    for (long k = 0; k < floes; ++k) {
      const double cx = 8 + 1.5 * (k % side), cy = 1.5 * (k / side) - 0.75 * side, t = 0.1 * (k % 17);
      for (int v = 0; v < 5; ++v) {
        const double a = t + 2 * M_PI * v / 5;
        specs[static_cast<std::size_t>(k)].outline_world_m.emplace_back(cx + 0.6 * std::cos(a), cy + 0.6 * std::sin(a));
      }
      specs[static_cast<std::size_t>(k)].velocity_mps = {0.01 * (k % 7), 0, 0};
    }
    world.floes.append(specs);
    RigidBody v;
    v.name = "box";
    v.role = BodyRole::Vessel;
    v.collision_pieces.push_back(makeBox({0, 0, 0}, {3, 1, 0.5}, "hull"));
    v.position_m = {3, 0, 0};
    world.bodies.push_back(v);
    world.vessel = 0;
  }

  Scenario sc;
  const double field_m = 1.5 * std::ceil(std::sqrt(static_cast<double>(floes)));
  sc.scene.tank.length_m = field_m + 20;
  sc.scene.tank.width_m = field_m + 4;
  sc.output.csv_file = "";   // the CSV is text formatting, not HDF5: measured by nobody here
  sc.output.snapshot_interval_steps = 0;
  std::filesystem::remove_all(out);
  ResultWriter writer(sc, out, runtime.threads());

  // 1. Time series: steps rows of 2 + 13*3 series + 8 counters + 8 timings doubles/int64s.
  const double series_bytes = static_cast<double>(steps) * 8.0 * (2 + 13 * 3 + 8 + 8);
  double t0 = now_s();
  StepRecord r;
  for (long s = 1; s <= steps; ++s) {
    r.step = s;
    r.time_s = 0.01 * s;
    r.contact_force_N = {std::sin(0.01 * s), std::cos(0.02 * s), 1e3 * std::sin(0.003 * s)};
    r.position_m = {0.001 * s, 0, -0.1};
    r.floes = floes;
    writer.writeStep(r);
  }
  writer.flush();
  const double series_s = now_s() - t0;

  // 2. Snapshots of the whole field (the vessel's static geometry first, as writeSnapshot(World) would).
  writer.writeVesselGeometry(captureVesselGeometry(world));
  double capture_s = 0, write_s = 0, snapshot_bytes = 0;
  std::uint64_t hash = 0;
  for (long k = 0; k < snapshots; ++k) {
    world.step = steps + k;
    world.time_s = 0.01 * static_cast<double>(world.step);
    world.bodies[0].position_m.x() += 0.5;   // the vessel advances, the floes drift (for the viewer sample)
    for (std::int64_t i = 0; i < world.floes.size(); ++i) world.floes.position_m(i, 0) += 0.05;
    t0 = now_s();
    const FloeSnapshot snap = captureSnapshot(world);
    capture_s += now_s() - t0;
    t0 = now_s();
    writer.writeSnapshot(snap);
    write_s += now_s() - t0;
    snapshot_bytes = 8.0 * (snap.vertices_m.size() + snap.position_m.size() + snap.orientation.size() +
                            snap.velocity_mps.size() + snap.angular_velocity_radps.size() + snap.thickness_m.size() +
                            snap.speed_mps.size() + snap.id.size() + snap.parent_id.size() + snap.vertex_offset.size() +
                            2 * snap.size() + snap.vertex_offset.back()) +
                     4.0 * snap.generation.size();
    hash = hashSnapshot(snap);
  }
  writer.close();
  const double file_mb = static_cast<double>(std::filesystem::file_size(writer.hdf5Path())) / 1e6;

  // Baseline: the same raw bytes through fwrite.
  const std::vector<char> raw(static_cast<std::size_t>(snapshot_bytes));
  const double raw_s = fwriteSeconds(out + "/raw.bin", raw);
  std::filesystem::remove(out + "/raw.bin");

  std::printf("stage=hdf5_timeseries steps=%ld threads=%d ms_total=%.2f us_per_step=%.3f MB_per_s=%.1f\n", steps,
              runtime.threads(), 1e3 * series_s, 1e6 * series_s / static_cast<double>(steps),
              series_bytes / 1e6 / series_s);
  std::printf("stage=hdf5_snapshot floes=%ld snapshots=%ld threads=%d ms_capture=%.2f ms_write=%.2f "
              "MB_per_s=%.1f bytes_per_floe=%.0f ratio_vs_fwrite=%.2f file_MB=%.1f hash=0x%016llx\n",
              floes, snapshots, runtime.threads(), 1e3 * capture_s / static_cast<double>(snapshots),
              1e3 * write_s / static_cast<double>(snapshots),
              snapshot_bytes * static_cast<double>(snapshots) / 1e6 / write_s, snapshot_bytes / static_cast<double>(floes),
              raw_s > 0 ? (write_s / static_cast<double>(snapshots)) / raw_s : 0.0, file_mb,
              static_cast<unsigned long long>(hash));
  if (!keep) std::filesystem::remove_all(out);
  else std::printf("kept %s\n", writer.hdf5Path().c_str());
  return 0;
}
