#pragma once
// Quick-look top view of one snapshot (issue 8): floes filled and coloured by fracture generation, speed or
// id, the level ice sheet, the vessel's footprint (the convex hull of each collision piece's vertices at the
// snapshot pose, projected on the water plane), the tank walls and a scale bar, rasterised into an RGB
// image for the PNG encoder. Polygons are filled by an even-odd scanline rule sampled at pixel centres,
// so a pixel is ice exactly when its centre lies inside a floe outline (what the tests check).
#include "io/png_writer.hpp"
#include "io/result_reader.hpp"
#include "io/result_writer.hpp"

#include <array>
#include <cstdint>
#include <limits>

namespace icetank {

enum class RenderColorBy { Generation, Speed, Id };

struct RenderOptions {
  int width_px = 1200;                                  // image width; height follows the view's aspect
  RenderColorBy color_by = RenderColorBy::Generation;
  double speed_max_mps = 0;                             // top of the speed colour scale; 0: snapshot maximum
  bool scale_bar = true;
  bool outlines = true;                                 // dark floe edges when a floe spans a few pixels
  // View window in world metres; NaN (default): the tank with a 2 % margin, or the floes' bounds without one.
  double x_min_m = std::numeric_limits<double>::quiet_NaN(), x_max_m = std::numeric_limits<double>::quiet_NaN();
  double y_min_m = std::numeric_limits<double>::quiet_NaN(), y_max_m = std::numeric_limits<double>::quiet_NaN();
};

// Colours of the picture (8-bit RGB), public so tests can look for them.
inline constexpr std::array<std::uint8_t, 3> kWaterRgb = {28, 62, 104};
inline constexpr std::array<std::uint8_t, 3> kLevelIceRgb = {214, 222, 232};
inline constexpr std::array<std::uint8_t, 3> kVesselRgb = {178, 34, 34};
inline constexpr std::array<std::uint8_t, 3> kWallRgb = {90, 90, 90};
inline constexpr std::array<std::uint8_t, 3> kScaleBarRgb = {255, 255, 255};
std::array<std::uint8_t, 3> generationColor(std::int32_t generation);   // generation 0 is near-white
std::array<std::uint8_t, 3> speedColor(double fraction);               // 0..1 along a blue-yellow-red ramp

// Where the picture lies in the world, and the scale bar it drew.
struct RenderFrame {
  double x_min_m = 0, y_max_m = 0;   // world position of the top-left image corner
  double metres_per_px = 1;
  double scale_bar_m = 0;            // length of the scale bar drawn (0: none)
  // Pixel (column, row) whose centre is nearest to world (x, y).
  std::array<int, 2> pixelOf(double x_m, double y_m) const;
};

// Renders `snapshot` (with `vessel` at the snapshot's vessel pose and `tank`). `frame_out` receives the
// mapping between pixels and metres.
RgbImage renderTopView(const FloeSnapshot& snapshot, const VesselGeometry& vessel, const TankInfo& tank,
                       const RenderOptions& options, RenderFrame* frame_out = nullptr);

}  // namespace icetank
