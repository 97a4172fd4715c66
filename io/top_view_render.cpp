// Top-view rasteriser (see top_view_render.hpp).
#include "io/top_view_render.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace icetank {

namespace {

using Rgb = std::array<std::uint8_t, 3>;
using CgalPoint = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;

class Canvas {
 public:
  Canvas(RgbImage& img, const RenderFrame& f) : img_(img), f_(f) {}

  // Even-odd scanline fill of the polygon xy[0..2n) (world metres), sampled at pixel centres.
  void fill(const double* xy, std::size_t n, const Rgb& c) {
    if (n < 3) return;
    double y_lo = xy[1], y_hi = xy[1];
    for (std::size_t k = 1; k < n; ++k) {
      y_lo = std::min(y_lo, xy[2 * k + 1]);
      y_hi = std::max(y_hi, xy[2 * k + 1]);
    }
    const double m = f_.metres_per_px;
    const int r0 = std::max(0, static_cast<int>(std::ceil((f_.y_max_m - y_hi) / m - 0.5)));
    const int r1 = std::min(img_.height - 1, static_cast<int>(std::floor((f_.y_max_m - y_lo) / m - 0.5)));
    for (int r = r0; r <= r1; ++r) {
      const double yc = f_.y_max_m - (r + 0.5) * m;
      xs_.clear();
      for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const double yi = xy[2 * i + 1], yj = xy[2 * j + 1];
        if ((yi <= yc) == (yj <= yc)) continue;
        const double xi = xy[2 * i], xj = xy[2 * j];
        xs_.push_back(xi + (yc - yi) * (xj - xi) / (yj - yi));
      }
      std::sort(xs_.begin(), xs_.end());
      for (std::size_t k = 0; k + 1 < xs_.size(); k += 2) {
        // Columns whose centre x_min + (c + 0.5) m lies in [xa, xb).
        const int c0 = std::max(0, static_cast<int>(std::ceil((xs_[k] - f_.x_min_m) / m - 0.5)));
        const int c1 = std::min(img_.width - 1, static_cast<int>(std::ceil((xs_[k + 1] - f_.x_min_m) / m - 0.5)) - 1);
        for (int col = c0; col <= c1; ++col) img_.set(col, r, c[0], c[1], c[2]);
      }
    }
  }

  // Closed polyline through xy[0..2n), one pixel wide (Bresenham).
  void outline(const double* xy, std::size_t n, const Rgb& c) {
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) line(xy[2 * j], xy[2 * j + 1], xy[2 * i], xy[2 * i + 1], c);
  }

  void line(double xa, double ya, double xb, double yb, const Rgb& c) {
    auto a = f_.pixelOf(xa, ya), b = f_.pixelOf(xb, yb);
    int x0 = a[0], y0 = a[1];
    const int dx = std::abs(b[0] - x0), dy = -std::abs(b[1] - y0);
    const int sx = x0 < b[0] ? 1 : -1, sy = y0 < b[1] ? 1 : -1;
    if (dx > 4 * img_.width || -dy > 4 * img_.height) return;   // far outside: not worth walking
    int err = dx + dy;
    for (;;) {
      img_.set(x0, y0, c[0], c[1], c[2]);
      if (x0 == b[0] && y0 == b[1]) break;
      const int e2 = 2 * err;
      if (e2 >= dy) { err += dy; x0 += sx; }
      if (e2 <= dx) { err += dx; y0 += sy; }
    }
  }

  void rectPx(int c0, int r0, int c1, int r1, const Rgb& c) {
    for (int r = std::max(0, r0); r <= std::min(img_.height - 1, r1); ++r)
      for (int col = std::max(0, c0); col <= std::min(img_.width - 1, c1); ++col) img_.set(col, r, c[0], c[1], c[2]);
  }

 private:
  RgbImage& img_;
  const RenderFrame& f_;
  std::vector<double> xs_;   // reused per scanline
};

Rgb lerp(const Rgb& a, const Rgb& b, double t) {
  Rgb out;
  for (int k = 0; k < 3; ++k) out[k] = static_cast<std::uint8_t>(std::lround(a[k] + (b[k] - a[k]) * t));
  return out;
}

Rgb idColor(std::uint64_t id) {   // a fixed pastel per id (SplitMix64 finaliser as the hash)
  std::uint64_t z = id + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return {static_cast<std::uint8_t>(120 + (z & 0x7f)), static_cast<std::uint8_t>(120 + ((z >> 8) & 0x7f)),
          static_cast<std::uint8_t>(120 + ((z >> 16) & 0x7f))};
}

// A "nice" length (1, 2 or 5 times a power of ten) close to a fifth of the view width.
double niceLength(double view_width_m) {
  const double target = 0.2 * view_width_m;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double f : {5.0, 2.0, 1.0})
    if (f * p <= target) return f * p;
  return p;
}

}  // namespace

std::array<std::uint8_t, 3> generationColor(std::int32_t generation) {
  static constexpr Rgb kPalette[] = {{240, 244, 248}, {160, 214, 250}, {255, 228, 120},
                                     {255, 168, 92},  {236, 100, 100}, {196, 128, 220}};
  const std::int32_t n = static_cast<std::int32_t>(sizeof kPalette / sizeof kPalette[0]);
  return kPalette[generation < 0 ? 0 : generation % n];
}

std::array<std::uint8_t, 3> speedColor(double fraction) {
  static constexpr Rgb kStops[] = {{48, 92, 200}, {64, 200, 220}, {244, 224, 72}, {206, 44, 36}};
  const double t = std::clamp(std::isfinite(fraction) ? fraction : 1.0, 0.0, 1.0) * 3.0;
  const int k = std::min(2, static_cast<int>(t));
  return lerp(kStops[k], kStops[k + 1], t - k);
}

std::array<int, 2> RenderFrame::pixelOf(double x_m, double y_m) const {
  return {static_cast<int>(std::floor((x_m - x_min_m) / metres_per_px)),
          static_cast<int>(std::floor((y_max_m - y_m) / metres_per_px))};
}

RgbImage renderTopView(const FloeSnapshot& s, const VesselGeometry& vessel, const TankInfo& tank,
                       const RenderOptions& o, RenderFrame* frame_out) {
  if (o.width_px < 8 || o.width_px > 20000)
    throw std::invalid_argument("render: width must be 8..20000 pixels, got " + std::to_string(o.width_px));
  // 1. The view window.
  double x0 = o.x_min_m, x1 = o.x_max_m, y0 = o.y_min_m, y1 = o.y_max_m;
  if (!(std::isfinite(x0) && std::isfinite(x1) && std::isfinite(y0) && std::isfinite(y1))) {
    if (tank.length_m > 0 && tank.width_m > 0) {
      const double mx = 0.02 * tank.length_m, my = 0.02 * tank.width_m + 0.02 * tank.length_m;
      x0 = -mx; x1 = tank.length_m + mx; y0 = -0.5 * tank.width_m - my; y1 = 0.5 * tank.width_m + my;
    } else {
      x0 = y0 = 1e300; x1 = y1 = -1e300;
      for (std::size_t k = 0; 2 * k + 1 < s.vertices_m.size(); ++k) {
        x0 = std::min(x0, s.vertices_m[2 * k]); x1 = std::max(x1, s.vertices_m[2 * k]);
        y0 = std::min(y0, s.vertices_m[2 * k + 1]); y1 = std::max(y1, s.vertices_m[2 * k + 1]);
      }
      if (!(x1 > x0 && y1 > y0)) { x0 = -1; x1 = 1; y0 = -1; y1 = 1; }
    }
  }
  if (!(x1 > x0 && y1 > y0)) throw std::invalid_argument("render: the view window is empty");
  RenderFrame f;
  f.x_min_m = x0;
  f.y_max_m = y1;
  f.metres_per_px = (x1 - x0) / o.width_px;
  const int height = std::clamp(static_cast<int>(std::lround((y1 - y0) / f.metres_per_px)), 1, 20000);
  RgbImage img(o.width_px, height, kWaterRgb[0], kWaterRgb[1], kWaterRgb[2]);
  Canvas canvas(img, f);

  // 2. Tank walls: everything outside [0, L] x [-W/2, W/2] is wall.
  if (tank.length_m > 0 && tank.width_m > 0) {
    const double big = 1e6 * (x1 - x0 + y1 - y0);
    const double L = tank.length_m, hw = 0.5 * tank.width_m;
    const double bands[4][8] = {{-big, -big, 0, -big, 0, big, -big, big},   {L, -big, big, -big, big, big, L, big},
                                {0, -big, L, -big, L, -hw, 0, -hw},        {0, hw, L, hw, L, big, 0, big}};
    if (tank.walls)
      for (const auto& b : bands) canvas.fill(b, 4, kWallRgb);
    const double rim[8] = {0, -hw, L, -hw, L, hw, 0, hw};
    canvas.outline(rim, 4, kWallRgb);
  }

  // 3. Level ice, then floes.
  for (std::size_t k = 0; k + 1 < s.level_ice_offset.size(); ++k)
    canvas.fill(&s.level_ice_vertices_m[2 * s.level_ice_offset[k]], s.level_ice_offset[k + 1] - s.level_ice_offset[k],
                kLevelIceRgb);
  double speed_max = o.speed_max_mps;
  if (!(speed_max > 0))
    for (double v : s.speed_mps) speed_max = std::max(speed_max, v);
  const Rgb edge = {60, 70, 80};
  for (std::size_t i = 0; i < s.size(); ++i) {
    Rgb c;
    switch (o.color_by) {
      case RenderColorBy::Speed: c = speedColor(speed_max > 0 ? s.speed_mps[i] / speed_max : 0.0); break;
      case RenderColorBy::Id: c = idColor(s.id[i]); break;
      default: c = generationColor(s.generation[i]);
    }
    const double* xy = &s.vertices_m[2 * s.vertex_offset[i]];
    const std::size_t n = s.vertex_offset[i + 1] - s.vertex_offset[i];
    canvas.fill(xy, n, c);
    if (o.outlines) {
      double r2 = 0;   // outline only floes several pixels wide, else they would be all edge
      for (std::size_t k = 1; k < n; ++k)
        r2 = std::max(r2, std::hypot(xy[2 * k] - xy[0], xy[2 * k + 1] - xy[1]));
      if (r2 > 6 * f.metres_per_px) canvas.outline(xy, n, edge);
    }
  }

  // 4. The vessel: per collision piece, the convex hull of its vertices at the snapshot pose.
  if (vessel.present && s.has_vessel) {
    for (std::size_t p = 0; p + 1 < vessel.piece_vertex_offset.size(); ++p) {
      std::vector<CgalPoint> pts, hull;
      for (std::uint64_t k = vessel.piece_vertex_offset[p]; k < vessel.piece_vertex_offset[p + 1]; ++k) {
        const Eigen::Vector3d b(vessel.piece_vertices_m[3 * k], vessel.piece_vertices_m[3 * k + 1],
                                vessel.piece_vertices_m[3 * k + 2]);
        const Eigen::Vector3d w = s.vessel_position_m + s.vessel_orientation * b;
        pts.emplace_back(w.x(), w.y());
      }
      CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
      std::vector<double> xy;
      for (const auto& q : hull) xy.insert(xy.end(), {q.x(), q.y()});
      canvas.fill(xy.data(), hull.size(), kVesselRgb);
      if (hull.size() >= 2) canvas.outline(xy.data(), hull.size(), {20, 20, 20});
    }
  }

  // 5. Scale bar, bottom left: a bar of a nice length with end ticks.
  if (o.scale_bar && img.width >= 40 && img.height >= 30) {
    f.scale_bar_m = niceLength(x1 - x0);
    const int len_px = static_cast<int>(std::lround(f.scale_bar_m / f.metres_per_px));
    const int c0 = 16, r = img.height - 16;
    canvas.rectPx(c0, r - 2, c0 + len_px, r + 1, kScaleBarRgb);
    canvas.rectPx(c0, r - 8, c0 + 1, r + 1, kScaleBarRgb);
    canvas.rectPx(c0 + len_px - 1, r - 8, c0 + len_px, r + 1, kScaleBarRgb);
  }
  if (frame_out) *frame_out = f;
  return img;
}

}  // namespace icetank
