// PNG encoding on zlib (see png_writer.hpp).
#include "io/png_writer.hpp"

#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace icetank {

RgbImage::RgbImage(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) : width(w), height(h) {
  rgb.resize(3 * static_cast<std::size_t>(w > 0 ? w : 0) * static_cast<std::size_t>(h > 0 ? h : 0));
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = r;
    rgb[i + 1] = g;
    rgb[i + 2] = b;
  }
}

namespace {

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {   // PNG integers are big-endian
  out.push_back(static_cast<std::uint8_t>(v >> 24));
  out.push_back(static_cast<std::uint8_t>(v >> 16));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}

// A chunk: length, type, data, CRC-32 over type and data (PNG spec Sec. 5.3).
void putChunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data, std::size_t size) {
  putU32(out, static_cast<std::uint32_t>(size));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  if (size) out.insert(out.end(), data, data + size);
  const uLong crc = crc32(0L, out.data() + type_at, static_cast<uInt>(4 + size));
  putU32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

std::vector<std::uint8_t> encodePng(const RgbImage& image, int deflate_level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw std::invalid_argument("encodePng: image must be non-empty with 3 * width * height bytes");
  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

  std::uint8_t ihdr[13];
  const std::uint32_t w = static_cast<std::uint32_t>(image.width), h = static_cast<std::uint32_t>(image.height);
  for (int k = 0; k < 4; ++k) {
    ihdr[k] = static_cast<std::uint8_t>(w >> (24 - 8 * k));
    ihdr[4 + k] = static_cast<std::uint8_t>(h >> (24 - 8 * k));
  }
  ihdr[8] = 8;    // bit depth
  ihdr[9] = 2;    // colour type: truecolour RGB
  ihdr[10] = 0;   // compression: deflate
  ihdr[11] = 0;   // filter method 0
  ihdr[12] = 0;   // no interlace
  putChunk(out, "IHDR", ihdr, sizeof ihdr);

  // Scanlines, each led by its filter type. "Up" (2) suits renders: rows repeat their neighbours.
  const std::size_t stride = 3 * static_cast<std::size_t>(w);
  std::vector<std::uint8_t> raw((stride + 1) * h);
  for (std::uint32_t y = 0; y < h; ++y) {
    std::uint8_t* row = &raw[y * (stride + 1)];
    const std::uint8_t* cur = &image.rgb[y * stride];
    row[0] = y == 0 ? 0 : 2;
    if (y == 0) {
      std::memcpy(row + 1, cur, stride);
      continue;
    }
    const std::uint8_t* prev = cur - stride;
    for (std::size_t i = 0; i < stride; ++i) row[1 + i] = static_cast<std::uint8_t>(cur[i] - prev[i]);
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> packed(packed_size);
  if (compress2(packed.data(), &packed_size, raw.data(), static_cast<uLong>(raw.size()), deflate_level) != Z_OK)
    throw std::runtime_error("encodePng: zlib compress2 failed");
  putChunk(out, "IDAT", packed.data(), packed_size);
  putChunk(out, "IEND", nullptr, 0);
  return out;
}

void writePng(const std::string& path, const RgbImage& image) {
  const std::vector<std::uint8_t> bytes = encodePng(image);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error("cannot open '" + path + "' for writing: " + std::strerror(errno));
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw std::runtime_error("writing '" + path + "' failed");
}

}  // namespace icetank
