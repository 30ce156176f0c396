// A seeded generator whose stream is the same on every platform (xoshiro256**, SplitMix64 seed).
#pragma once

#include <cstdint>

namespace rainslide::engine {

// Uniform doubles are built from the top 53 bits ourselves: std distributions differ between
// standard libraries, and bit-identical runs need the same draws everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0, std::uint64_t stream = 0) {
    std::uint64_t s = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 1));
    for (auto& word : state_) word = split_mix(s);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t split_mix(std::uint64_t& s) {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_[4]{};
};

// Counter-based uniform in [0, 1): a pure function of (key, counter), so the draw of particle i at
// rain step k does not depend on the order particles are visited, and loops over particles
// carry no dependency through a generator state.
inline double counter_uniform(std::uint64_t key, std::uint64_t counter) {
  std::uint64_t z = key + counter * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// Stream numbers: one generator per stochastic source (ARCHITECTURE.md "Determinism").
inline constexpr std::uint64_t kRainStream = 1;
inline constexpr std::uint64_t kSurfaceStream = 2;
inline constexpr std::uint64_t kScriptStream = 3;
inline constexpr std::uint64_t kInitialStream = 4;

}  // namespace rainslide::engine
