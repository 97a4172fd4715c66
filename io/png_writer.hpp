#pragma once
// A minimal PNG encoder for the quick-look pictures (issue 8): 8-bit RGB, no interlacing, one IDAT chunk
// compressed with zlib's deflate, chunk CRCs by zlib's crc32 (PNG spec, ISO/IEC 15948, Sec. 5 and 11).
// zlib is the one dependency; it already comes with HDF5.
#include <cstdint>
#include <string>
#include <vector>

namespace icetank {

// An 8-bit RGB raster, row-major, top row first (the order PNG stores).
struct RgbImage {
  int width = 0, height = 0;           // pixels
  std::vector<std::uint8_t> rgb;       // 3 * width * height

  RgbImage() = default;
  RgbImage(int w, int h, std::uint8_t r = 0, std::uint8_t g = 0, std::uint8_t b = 0);
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    if (!inside(x, y)) return;
    std::uint8_t* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
    p[0] = r; p[1] = g; p[2] = b;
  }
  const std::uint8_t* pixel(int x, int y) const { return &rgb[3 * (static_cast<std::size_t>(y) * width + x)]; }
};

// The PNG file bytes of `image` (deflate level 0..9). Throws std::invalid_argument for an empty image.
std::vector<std::uint8_t> encodePng(const RgbImage& image, int deflate_level = 6);

// Writes encodePng(image) to `path`; throws std::runtime_error naming the path when it cannot be written.
void writePng(const std::string& path, const RgbImage& image);

}  // namespace icetank
