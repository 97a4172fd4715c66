#pragma once
// Counter-based random numbers: a draw depends only on (seed, stream, step, key), never on the thread that
// makes it or on the order of draws, so parallel stages stay deterministic at any thread count.
// SplitMix64 finaliser (Steele, Lea & Flood 2014) as the mixing function.
#include <cstdint>

namespace icetank {

inline constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Named streams keep the draws of different stages independent.
enum class RandomStream : std::uint64_t { CrushingGamma = 1, Wedges = 2, CrackAngle = 3, IceField = 4, IceProperties = 5 };

struct CounterRng {
  std::uint64_t state;
  constexpr CounterRng(std::uint64_t seed, RandomStream stream, std::uint64_t step, std::uint64_t key)
      : state(mix64(mix64(mix64(seed ^ (static_cast<std::uint64_t>(stream) << 56)) ^ step) ^ key)) {}
  constexpr std::uint64_t next() { return state = mix64(state); }
  // Uniform in [0, 1) with 53 random bits.
  constexpr double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  constexpr double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi].
  constexpr int integer(int lo, int hi) {
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
};

}  // namespace icetank
