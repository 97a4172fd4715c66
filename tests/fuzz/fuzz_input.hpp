#pragma once
// Shared by the libFuzzer targets (tests/fuzz): the input as text, and as a scratch file for the readers that
// take a path. A reader may refuse any input with InputError (or Hdf5Error); anything else escaping, a crash,
// a sanitizer report, a leak or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace icetank::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A per-process scratch file holding the input (readers that only take a path read it back).
inline const std::string& writeScratch(const std::uint8_t* data, std::size_t size, const char* suffix) {
  static const std::string path = "/tmp/icetank_fuzz_" + std::to_string(::getpid()) + suffix;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f) {
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace icetank::fuzz
