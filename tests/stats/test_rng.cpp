// The bootstrap generator reproduces the published SplitMix64 / xoshiro256** streams.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstddef>
#include <cstdint>

#include "stats/rng.hpp"

using rainslide::stats::Rng;

TEST_CASE("SplitMix64 matches the published outputs for seed 0", "[rng]") {
  // Reference values of Vigna's splitmix64.c seeded with 0.
  std::uint64_t s = 0;
  CHECK(Rng::split_mix64(s) == 0xe220a8397b1dcdafULL);
  CHECK(Rng::split_mix64(s) == 0x6e789e6aa1b965f4ULL);
  CHECK(Rng::split_mix64(s) == 0x06c45d188009454fULL);
}

TEST_CASE("xoshiro256** from state {1 2 3 4} gives the hand-computed first outputs", "[rng]") {
  // Worked by hand: out = rotl(s1 * 5, 7) * 9.
  // 1st: s1 = 2 -> rotl(10, 7) = 1280 -> 11520.
  // update -> s = {7, 0, 262146, 6 << 45}; 2nd: s1 = 0 -> 0.
  // update -> s1 = 262146 ^ 7 = 262149; 3rd: 262149 * 5 = 1310745, << 7 = 167775360, * 9.
  Rng r = Rng::from_state(1, 2, 3, 4);
  CHECK(r.next() == 11520ULL);
  CHECK(r.next() == 0ULL);
  CHECK(r.next() == 1509978240ULL);
}

TEST_CASE("uniform doubles come from the top 53 bits", "[rng]") {
  // 11520 >> 11 = 5, so the first uniform is 5 * 2^-53 and the (0, 1] variant 6 * 2^-53.
  Rng a = Rng::from_state(1, 2, 3, 4);
  CHECK(a.uniform() == 5.0 * 0x1.0p-53);
  Rng b = Rng::from_state(1, 2, 3, 4);
  CHECK(b.uniform_positive() == 6.0 * 0x1.0p-53);

  Rng c(12345);
  double lo = 1.0, hi = 0.0;
  bool in_range = true;
  for (int i = 0; i < 100000; ++i) {
    const double u = c.uniform(), v = c.uniform_positive();
    in_range = in_range && u >= 0.0 && u < 1.0 && v > 0.0 && v <= 1.0;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  CHECK(in_range);
  CHECK(lo < 1e-3);
  CHECK(hi > 1.0 - 1e-3);
}

TEST_CASE("below(n) stays in range and the same seed gives the same stream", "[rng]") {
  Rng a(7), b(7);
  bool in_range = true, same = true;
  std::size_t hits[3] = {0, 0, 0};
  for (int i = 0; i < 3000; ++i) {
    const auto k = a.below(3);
    in_range = in_range && k < 3;
    same = same && k == b.below(3);
    if (k < 3) ++hits[k];
  }
  CHECK(in_range);
  CHECK(same);
  for (auto h : hits) CHECK(h > 800);  // 1000 expected each; 800 is > 7 sigma away
  Rng c(7), d(8);
  CHECK(c.next() != d.next());
}
