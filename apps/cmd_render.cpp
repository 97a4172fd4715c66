// icetank render RESULT.h5 --time T --png FILE.png [--every N] [--width PX] [--color generation|speed|id]
// icetank render RESULT.h5 --movie FILE.mp4 [--every N] [--fps F] ...
//
// Quick-look top view of a result file (issue 8): the snapshot nearest to T, or with --every N every Nth
// snapshot as a numbered sequence FILE_000000.png, FILE_000001.png, ..., or with --movie a film of every
// (Nth) snapshot encoded by ffmpeg (apps/movie_encoder.hpp: H.264, yuv420p, even dimensions; issue 17).
#include "apps/cli_values.hpp"
#include "apps/command_help.hpp"
#include "apps/commands.hpp"
#include "apps/movie_encoder.hpp"
#include "io/png_writer.hpp"
#include "io/result_reader.hpp"
#include "io/top_view_render.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

namespace icetank::cli {

namespace {

constexpr std::int64_t kMaxEvery = 1'000'000'000;   // a stride beyond any snapshot count

int usage(const std::string& problem) {
  std::cerr << "icetank render: " << problem << "\n" << findCommandHelp("render")->text;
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
  std::string result, png, movie;
  double fps = 25;
  std::optional<double> time_s;
  std::int64_t every = 0;
  RenderOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if ((a == "--time" || a == "--png" || a == "--every" || a == "--width" || a == "--color" ||
         a == "--speed-max" || a == "--movie" || a == "--fps") && !has_value)
      return usage(a + " needs a value");
    if (a == "--time") {
      time_s = numberOption(a, args[++i], 0);
    } else if (a == "--png") {
      png = args[++i];
    } else if (a == "--movie") {
      movie = args[++i];
    } else if (a == "--fps") {
      fps = numberOption(a, args[++i], 0, 240, true);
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
      throw UnknownOption(a);
    } else if (result.empty()) {
      result = a;
    } else {
      return usage("one result file only (got '" + result + "' and '" + a + "')");
    }
  }
  if (result.empty()) return usage("no result file given");
  if (!movie.empty()) {
    if (!png.empty() || time_s) return usage("--movie excludes --png and --time (it draws every Nth snapshot)");
  } else {
    if (png.empty()) return usage("--png FILE.png (or --movie FILE.mp4) is required");
    if (!time_s && every == 0) return usage("give --time T or --every N");
    if (time_s && every > 0) return usage("--time and --every exclude each other");
  }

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
  if (!movie.empty()) {
    const std::size_t stride = every > 0 ? static_cast<std::size_t>(every) : 1;
    std::unique_ptr<MovieEncoder> film;   // started at the first frame, whose size it takes
    RgbImage first;
    for (std::size_t i = 0; i < reader.snapshots().size(); i += stride) {
      const RgbImage img = evenFrame(renderTopView(reader.readSnapshot(i), vessel, tank, options));
      if (!film) film = std::make_unique<MovieEncoder>(movie, img.width, img.height, fps), first = img;
      film->addFrame(img);
    }
    film->finish();
    std::cout << "wrote " << movie << " (" << film->frames() << " frames of " << first.width << " x " << first.height
              << " px at " << fps << " frames/s, H.264 yuv420p)\n";
    return 0;
  }
  std::size_t k = 0;
  for (std::size_t i = 0; i < reader.snapshots().size(); i += static_cast<std::size_t>(every)) draw(i, sequenceName(png, k++));
  return 0;
}

}  // namespace icetank::cli
