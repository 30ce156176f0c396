// The force loop over a flat Verlet pair list, vectorised: several pairs' arithmetic at once,
// then their forces added one pair at a time in list order. Every path (SSE2 baseline, AVX2
// where the CPU has it) computes the same bits per pair and adds them in the same order, so the
// results do not depend on the machine the run happens on.
#pragma once

#include <cstddef>

#include "engine/pair_potential.hpp"

namespace rainslide::engine {

// Pair lists passed to accumulate_pair_forces are padded to a multiple of this.
inline constexpr int kPairBlock = 4;

enum class SimdPath {
  kAuto,      // the widest this CPU supports
  kBaseline,  // 2 lanes: SSE2 on every x86-64 CPU (NEON on ARM)
};

// Which particles of each pair receive its force. The force is computed alike in all three, so
// a pair split between two threads (kOnlyA in one, kOnlyB in the other) adds the same bits as
// kBoth would.
enum class PairSides {
  kBoth,   // -f on a, +f on b
  kOnlyA,  // -f on a; b is not written
  kOnlyB,  // +f on b; a is not written
};

struct PairList {
  // Pair p is the particles at a[p], b[p]: offsets into the interleaved arrays, 2 x the
  // particle's index (stored doubled so the loop does no index arithmetic).
  const int* a = nullptr;
  const int* b = nullptr;
  std::size_t count = 0;   // a multiple of kPairBlock; padding pairs lie beyond the cutoff
};

// Adds to force the interaction force of every listed pair closer than the cutoff (Eqs. 6-7,
// Newton's third law: -f on a, +f on b). position and force hold (x, y) interleaved: particle k
// at [2k], [2k + 1]. Periodic directions use the minimum image; the box must be at least three
// reaches of the list wide. Returns the smallest squared separation among the listed pairs
// (+inf for an empty list).
Real accumulate_pair_forces(const PairPotential& potential, const Domain& domain,
                            const PairList& pairs, const Real* position, Real* force,
                            SimdPath path = SimdPath::kAuto, PairSides sides = PairSides::kBoth);

// Sum of the pair energies (Eq. 6, as truncated) over the listed pairs closer than the cutoff.
[[nodiscard]] Real pair_energy(const PairPotential& potential, const Domain& domain,
                               const PairList& pairs, const Real* position);

// Whether SimdPath::kAuto takes a wider path than the baseline on this CPU.
[[nodiscard]] bool wide_simd_available();

}  // namespace rainslide::engine
