// icetank render RESULT.h5 --time T --png FILE.png [--every N] [--width PX] [--color generation|speed|id]
//
// Quick-look top view of a result file (issue 8): the snapshot nearest to T, or with --every N every Nth
// snapshot as a numbered sequence FILE_000000.png, FILE_000001.png, ... that ffmpeg turns into a film:
//   ffmpeg -framerate 25 -i FILE_%06d.png -pix_fmt yuv420p film.mp4
#include "apps/cli_values.hpp"
#include "apps/commands.hpp"
#include "io/png_writer.hpp"
#include "io/result_reader.hpp"
#include "io/top_view_render.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <string>

namespace icetank::cli {

namespace {

constexpr std::int64_t kMaxEvery = 1'000'000'000;   // a stride beyond any snapshot count

int usage(const std::string& problem) {
  std::cerr << "icetank render: " << problem << "\n"
            << "usage: icetank render RESULT.h5 --time T --png FILE.png [--every N] [--width PX]\n"
            << "                      [--color generation|speed|id] [--speed-max V]\n"
            << "  --time T       seconds >= 0; the snapshot nearest to T is drawn\n"
            << "  --every N      (N >= 1) instead of --time: every Nth snapshot, as FILE_000000.png, FILE_000001.png, ...\n"
            << "  --width PX     image width, 8..20000 pixels (default 1200; the height follows the tank)\n"
            << "  --color        floe colouring (default generation)\n"
            << "  --speed-max V  top of the speed colour scale [m/s] (default: each snapshot's maximum)\n";
  return 2;
}

std::string sequenceName(const std::string& png, std::size_t k) {
  std::filesystem::path p(png);
  char num[32];
  std::snprintf(num, sizeof num, "_%06zu", k);
  const std::string ext = p.has_extension() ? p.extension().string() : std::string(".png");
  p.replace_extension();
  return p.string() + num + ext;
}

}  // namespace

int renderCommand(const Args& args) {
  std::string result, png;
  std::optional<double> time_s;
  std::int64_t every = 0;
  RenderOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--help" || a == "-h") return usage("top view of a result file as PNG"), 0;
    if ((a == "--time" || a == "--png" || a == "--every" || a == "--width" || a == "--color" ||
         a == "--speed-max") && !has_value)
      return usage(a + " needs a value");
    if (a == "--time") {
      time_s = numberOption(a, args[++i], 0);
    } else if (a == "--png") {
      png = args[++i];
    } else if (a == "--every") {
      every = integerOption(a, args[++i], 1, kMaxEvery);
    } else if (a == "--width") {
      options.width_px = static_cast<int>(integerOption(a, args[++i], 8, 20000));
    } else if (a == "--color") {
      const std::string c = args[++i];
      if (c == "generation") options.color_by = RenderColorBy::Generation;
      else if (c == "speed") options.color_by = RenderColorBy::Speed;
      else if (c == "id") options.color_by = RenderColorBy::Id;
      else return usage("--color wants generation, speed or id, got '" + c + "'");
    } else if (a == "--speed-max") {
      options.speed_max_mps = numberOption(a, args[++i], 0, std::numeric_limits<double>::infinity(), true);
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + a + "'");
    } else if (result.empty()) {
      result = a;
    } else {
      return usage("one result file only (got '" + result + "' and '" + a + "')");
    }
  }
  if (result.empty()) return usage("no result file given");
  if (png.empty()) return usage("--png FILE.png is required");
  if (!time_s && every == 0) return usage("give --time T or --every N");
  if (time_s && every > 0) return usage("--time and --every exclude each other");

  const ResultReader reader(result);   // Hdf5Error (caught by main) names the file if it is unreadable
  if (reader.snapshots().empty()) {
    std::cerr << "icetank render: '" << result << "' holds no snapshots (output snapshot_interval_steps = 0?)\n";
    return 1;
  }
  const VesselGeometry vessel = reader.vesselGeometry();
  const TankInfo tank = reader.tank();
  auto draw = [&](std::size_t index, const std::string& path) {
    RenderFrame frame;
    const RgbImage img = renderTopView(reader.readSnapshot(index), vessel, tank, options, &frame);
    writePng(path, img);
    const auto& info = reader.snapshots()[index];
    std::cout << "wrote " << path << " (" << img.width << " x " << img.height << " px, step " << info.step
              << ", t = " << info.time_s << " s, " << info.floes << " floes, scale bar " << frame.scale_bar_m
              << " m, " << frame.metres_per_px << " m/px)\n";
  };
  if (time_s) {
    draw(reader.nearestSnapshot(*time_s), png);
    return 0;
  }
  std::size_t k = 0;
  for (std::size_t i = 0; i < reader.snapshots().size(); i += static_cast<std::size_t>(every)) draw(i, sequenceName(png, k++));
  return 0;
}

}  // namespace icetank::cli
