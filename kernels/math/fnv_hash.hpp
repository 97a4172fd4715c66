#pragma once
// FNV-1a, 64 bit: the hash of the determinism checks (state hashes) and of the checkpoint checksum.
// Not cryptographic; it detects changed or truncated bytes, not tampering.
#include <cstddef>
#include <cstdint>

namespace icetank {

struct Fnv1a64 {
  static constexpr std::uint64_t kOffsetBasis = 1469598103934665603ull;
  static constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t value = kOffsetBasis;

  void mix(const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) value = (value ^ b[i]) * kPrime;
  }
  template <class T>
  void mixValue(const T& v) { mix(&v, sizeof v); }
};

}  // namespace icetank
