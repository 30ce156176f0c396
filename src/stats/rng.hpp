// The seeded generator behind the bootstrap: the engine's xoshiro256**, same stream everywhere.
#pragma once

#include <cstdint>

#include "engine/rng.hpp"

namespace rainslide::stats {

// Seeded by SplitMix64 from the seed alone. Uniform doubles are built from the top 53 bits:
// std::uniform_real_distribution and friends differ between standard libraries, and a bootstrap
// p-value must be reproducible from its seed alone.
class Rng : public engine::Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine::Rng(engine::Rng::from_plain_seed(seed)) {}
  static Rng from_state(std::uint64_t s0, std::uint64_t s1, std::uint64_t s2, std::uint64_t s3) {
    return Rng(engine::Rng::from_state(s0, s1, s2, s3));
  }

 private:
  explicit Rng(const engine::Rng& state) : engine::Rng(state) {}
};

}  // namespace rainslide::stats
