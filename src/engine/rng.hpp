// A seeded generator whose stream is the same on every platform (xoshiro256**, SplitMix64 seed).
#pragma once

#include <cstdint>

namespace rainslide::engine {

// Uniform doubles are built from the top 53 bits ourselves: std distributions differ between
// standard libraries, and bit-identical runs need the same draws everywhere.
class Rng {
 public:
  // Seeded through SplitMix64 from the seed mixed with a stream number (one stream per source).
  explicit Rng(std::uint64_t seed = 0, std::uint64_t stream = 0) {
    std::uint64_t s = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 1));
    for (auto& word : state_) word = split_mix64(s);
  }
  // Seeded through SplitMix64 from the seed alone (the statistics' bootstrap streams).
  static Rng from_plain_seed(std::uint64_t seed) {
    Rng r;
    for (auto& word : r.state_) word = split_mix64(seed);
    return r;
  }
  // An explicit xoshiro256** state (for checks against the reference outputs).
  static Rng from_state(std::uint64_t s0, std::uint64_t s1, std::uint64_t s2, std::uint64_t s3) {
    Rng r;
    r.state_[0] = s0;
    r.state_[1] = s1;
    r.state_[2] = s2;
    r.state_[3] = s3;
    return r;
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

  // Uniform in [0, 1), multiples of 2^-53.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in (0, 1]: safe to take the logarithm of, as inverse-transform sampling does.
  double uniform_positive() { return (static_cast<double>(next() >> 11) + 1.0) * 0x1.0p-53; }
  // Uniform integer in [0, n), n >= 1, from the 53-bit uniform (bias ~ n 2^-53, irrelevant for
  // resampling indices); the min guards the one rounding case that could give n.
  std::uint64_t below(std::uint64_t n) {
    const auto k = static_cast<std::uint64_t>(uniform() * static_cast<double>(n));
    return k < n ? k : n - 1;
  }

  // One SplitMix64 step: advances `s` and returns the mixed output.
  static std::uint64_t split_mix64(std::uint64_t& s) {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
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

// Stream numbers: one generator per stochastic source (docs/architecture.md "Determinism").
inline constexpr std::uint64_t kRainStream = 1;
inline constexpr std::uint64_t kSurfaceStream = 2;
inline constexpr std::uint64_t kScriptStream = 3;
inline constexpr std::uint64_t kInitialStream = 4;

}  // namespace rainslide::engine
