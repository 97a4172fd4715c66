// Quick-look output: the PNG encoder (checked by an independent decoder on zlib's inflate) and the top-view
// rasteriser (checked pixel by pixel against a brute-force point-in-polygon oracle).
#include <catch2/catch.hpp>

#include "io/png_writer.hpp"
#include "io/result_reader.hpp"
#include "io/result_writer.hpp"
#include "io/top_view_render.hpp"
#include "kernels/geometry/triangle_mesh.hpp"

#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

using namespace icetank;

namespace {

std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

// A PNG decoder for 8-bit RGB written independently of the encoder: walks the chunks, checks every CRC,
// inflates the IDAT stream and undoes all five scanline filters (PNG spec Sec. 9).
RgbImage decodePng(const std::vector<std::uint8_t>& png) {
  static const std::uint8_t sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  REQUIRE(png.size() > 8);
  REQUIRE(std::equal(sig, sig + 8, png.begin()));
  std::size_t at = 8;
  int w = 0, h = 0;
  std::vector<std::uint8_t> idat;
  bool ended = false;
  while (at + 12 <= png.size()) {
    const std::uint32_t len = be32(&png[at]);
    const std::string type(reinterpret_cast<const char*>(&png[at + 4]), 4);
    REQUIRE(at + 12 + len <= png.size());
    const uLong crc = crc32(0L, &png[at + 4], 4 + len);
    CHECK(be32(&png[at + 8 + len]) == static_cast<std::uint32_t>(crc));
    const std::uint8_t* data = &png[at + 8];
    if (type == "IHDR") {
      REQUIRE(len == 13);
      w = static_cast<int>(be32(data));
      h = static_cast<int>(be32(data + 4));
      CHECK(data[8] == 8);
      CHECK(data[9] == 2);
      CHECK(data[12] == 0);
    } else if (type == "IDAT") {
      idat.insert(idat.end(), data, data + len);
    } else if (type == "IEND") {
      ended = true;
    }
    at += 12 + len;
  }
  CHECK(ended);
  CHECK(at == png.size());
  const std::size_t stride = 3 * static_cast<std::size_t>(w);
  std::vector<std::uint8_t> raw((stride + 1) * h);
  uLongf raw_size = raw.size();
  REQUIRE(uncompress(raw.data(), &raw_size, idat.data(), idat.size()) == Z_OK);
  REQUIRE(raw_size == raw.size());
  RgbImage img(w, h);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t f = raw[y * (stride + 1)];
    REQUIRE(f <= 4);
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= 3 ? img.rgb[y * stride + i - 3] : 0;
      const int b = y > 0 ? img.rgb[(y - 1) * stride + i] : 0;
      const int c = (i >= 3 && y > 0) ? img.rgb[(y - 1) * stride + i - 3] : 0;
      int pred = 0;
      if (f == 1) pred = a;
      if (f == 2) pred = b;
      if (f == 3) pred = (a + b) / 2;
      if (f == 4) {
        const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
        pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
      }
      img.rgb[y * stride + i] = static_cast<std::uint8_t>(raw[y * (stride + 1) + 1 + i] + pred);
    }
  }
  return img;
}

bool is(const std::uint8_t* p, const std::array<std::uint8_t, 3>& c) { return p[0] == c[0] && p[1] == c[1] && p[2] == c[2]; }

FloeSpec rectangle(double x0, double y0, double a, double b) {
  FloeSpec s;
  s.outline_world_m = {{x0, y0}, {x0 + a, y0}, {x0 + a, y0 + b}, {x0, y0 + b}};
  s.thickness_m = 0.5;
  return s;
}

// Removes this process's temporary files when the suite ends (a forked child leaves by _Exit, not here).
struct TempCleanup {
  ~TempCleanup() {
    std::error_code ec;
    for (const char* d : {"icetank_test_png_", "icetank_test_render_"})
      std::filesystem::remove_all(std::filesystem::temp_directory_path() / (d + std::to_string(::getpid())), ec);
  }
} temp_cleanup;

struct Rect {
  double x0, y0, x1, y1;
};

}  // namespace

TEST_CASE("the PNG encoder writes chunks with valid CRCs and a zlib stream that decodes to the pixels",
          "[io][render][png]") {
  RgbImage img(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      img.set(x, y, static_cast<std::uint8_t>(37 * x + y), static_cast<std::uint8_t>(255 - 50 * y),
              static_cast<std::uint8_t>((x * y) % 256));
  for (int level : {0, 6, 9}) {
    const RgbImage back = decodePng(encodePng(img, level));
    REQUIRE(back.width == 7);
    REQUIRE(back.height == 5);
    CHECK(back.rgb == img.rgb);
  }
  CHECK_THROWS_AS(encodePng(RgbImage()), std::invalid_argument);
}

TEST_CASE("a known drawing keeps its pixel values through the PNG file", "[io][render][png]") {
  RgbImage img(16, 9, 10, 20, 30);
  for (int x = 0; x < 16; ++x) img.set(x, 4, 255, 0, 0);   // a red horizontal line in row 4
  img.set(15, 8, 1, 2, 3);
  const auto dir = std::filesystem::temp_directory_path() / ("icetank_test_png_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "known.png").string();
  writePng(path, img);
  std::ifstream f(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const RgbImage back = decodePng(bytes);
  CHECK(is(back.pixel(0, 0), {10, 20, 30}));
  CHECK(is(back.pixel(7, 4), {255, 0, 0}));
  CHECK(is(back.pixel(7, 5), {10, 20, 30}));
  CHECK(is(back.pixel(15, 8), {1, 2, 3}));
  CHECK_THROWS_AS(writePng("/nonexistent-dir/for/sure/x.png", img), std::runtime_error);
}

TEST_CASE("a top view has ice pixels exactly where pixel centres lie inside a floe", "[io][render]") {
  // Rectangles with corners off the half-pixel grid, so no pixel centre lies on an edge.
  const std::vector<Rect> rects = {{1.13, 1.07, 4.91, 2.93}, {6.21, 0.33, 7.77, 4.61}, {2.52, 3.41, 5.05, 4.44}};
  World w;
  std::vector<FloeSpec> specs;
  for (const Rect& r : rects) specs.push_back(rectangle(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0));
  w.floes.append(specs);
  const FloeSnapshot s = captureSnapshot(w);
  RenderOptions o;
  o.width_px = 200;
  o.x_min_m = 0;
  o.x_max_m = 10;
  o.y_min_m = 0;
  o.y_max_m = 5;
  o.scale_bar = false;
  o.outlines = false;
  RenderFrame frame;
  const RgbImage img = renderTopView(s, VesselGeometry{}, TankInfo{}, o, &frame);
  REQUIRE(img.width == 200);
  REQUIRE(img.height == 100);
  CHECK(frame.metres_per_px == Approx(0.05));
  std::size_t ice = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const double cx = (x + 0.5) * 0.05, cy = 5.0 - (y + 0.5) * 0.05;
      bool inside = false;
      for (const Rect& r : rects) inside |= cx > r.x0 && cx < r.x1 && cy > r.y0 && cy < r.y1;
      CHECK(is(img.pixel(x, y), inside ? generationColor(0) : kWaterRgb));
      ice += inside;
    }
  }
  // The ice pixel count approximates the floe area over the pixel area (each side within one pixel).
  double area = 0;
  for (const Rect& r : rects) area += (r.x1 - r.x0) * (r.y1 - r.y0);
  CHECK(static_cast<double>(ice) == Approx(area / (0.05 * 0.05)).epsilon(0.06));
}

TEST_CASE("floes are coloured by generation or by speed as asked", "[io][render]") {
  World w;
  std::vector<FloeSpec> specs = {rectangle(1, 1, 2, 2), rectangle(5, 1, 2, 2)};
  specs[0].generation = 0;
  specs[1].generation = 2;
  specs[1].velocity_mps = {0.3, 0.4, 0};   // speed 0.5, the maximum
  w.floes.append(specs);
  const FloeSnapshot s = captureSnapshot(w);
  RenderOptions o;
  o.width_px = 80;
  o.x_min_m = 0; o.x_max_m = 8; o.y_min_m = 0; o.y_max_m = 4;
  o.outlines = false;
  o.scale_bar = false;
  RenderFrame f;
  const RgbImage gen = renderTopView(s, {}, {}, o, &f);
  const auto a = f.pixelOf(2, 2), b = f.pixelOf(6, 2);
  CHECK(is(gen.pixel(a[0], a[1]), generationColor(0)));
  CHECK(is(gen.pixel(b[0], b[1]), generationColor(2)));
  o.color_by = RenderColorBy::Speed;
  const RgbImage spd = renderTopView(s, {}, {}, o, &f);
  CHECK(is(spd.pixel(a[0], a[1]), speedColor(0.0)));
  CHECK(is(spd.pixel(b[0], b[1]), speedColor(1.0)));
}

TEST_CASE("the vessel footprint is drawn at its snapshot pose and the walls outside the tank", "[io][render]") {
  World w;
  w.floes.append({rectangle(2, -1, 1, 1)});
  RigidBody v;
  v.role = BodyRole::Vessel;
  v.collision_pieces.push_back(makeBox({0, 0, 0}, {4, 1, 1}, "hull"));
  v.position_m = {10, 0, 0};
  v.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));   // bow to +y
  w.bodies.push_back(v);
  w.vessel = 0;
  const FloeSnapshot s = captureSnapshot(w);
  const VesselGeometry g = captureVesselGeometry(w);
  TankInfo tank;
  tank.length_m = 20;
  tank.width_m = 12;
  tank.walls = true;
  RenderOptions o;
  o.width_px = 400;
  o.scale_bar = true;
  RenderFrame f;
  const RgbImage img = renderTopView(s, g, tank, o, &f);
  auto at = [&](double x, double y) { const auto p = f.pixelOf(x, y); return img.pixel(p[0], p[1]); };
  CHECK(is(at(10, 0), kVesselRgb));
  CHECK(is(at(10, 3.5), kVesselRgb));    // inside the yawed box (|y| < 4, |x - 10| < 1)
  CHECK(is(at(13, 0), kWaterRgb));       // inside the unyawed box only
  CHECK(is(at(2.5, -0.5), generationColor(0)));
  CHECK(is(at(10, 6.2), kWallRgb));      // beyond the side wall y = W/2
  CHECK(is(at(-0.2, 0), kWallRgb));      // behind the end wall x = 0
  CHECK(f.scale_bar_m == 2.0);           // a fifth of the 20.8 m wide view, rounded down to 1-2-5
}

TEST_CASE("a snapshot renders the same after a round trip through the result file", "[io][render]") {
  World w;
  std::vector<FloeSpec> specs;
  for (int k = 0; k < 30; ++k) {
    FloeSpec f = rectangle(1.5 * (k % 10) + 0.3, -4 + 2.5 * (k / 10), 1.1, 0.9);
    f.generation = static_cast<std::uint16_t>(k % 4);
    specs.push_back(f);
  }
  w.floes.append(specs);
  Scenario sc;
  sc.scene.tank.length_m = 16;
  sc.scene.tank.width_m = 10;
  const auto dir = std::filesystem::temp_directory_path() / ("icetank_test_render_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    ResultWriter rw(sc, dir.string(), 1);
    rw.writeSnapshot(w);
  }
  ResultReader r((dir / "result.h5").string());
  const RgbImage from_file = renderTopView(r.readSnapshot(r.nearestSnapshot(0.0)), r.vesselGeometry(), r.tank(), {});
  TankInfo tank;
  tank.length_m = 16;
  tank.width_m = 10;
  tank.walls = true;
  const RgbImage direct = renderTopView(captureSnapshot(w), {}, tank, {});
  CHECK(from_file.width == direct.width);
  CHECK(from_file.rgb == direct.rgb);
}
