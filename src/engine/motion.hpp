// The per-particle passes of a sub-step (Eqs. 10-14): half kick, drift, and the bound on the
// sub-step. Each runs over a list of movers or, when everyone moves, over all particles with
// SIMD (AVX2 where the CPU has it); every path gives the same bits.
#pragma once

#include <functional>

#include "engine/params.hpp"
#include "engine/workers.hpp"

namespace rainslide::engine {

// Views of the particle arrays the passes read and write, indexed by particle id.
struct MotionArrays {
  Real* x;
  Real* y;
  Real* vx;
  Real* vy;
  const Real* fx;        // [force] interaction force
  const Real* fy;
  const Real* total_mass;    // [mass] m + w (Eq. 4's mass), for the movers at least
  const Real* inverse_mass;  // [1/mass] 1 / (m + w), kept with it so no pass divides by it
  const Real* g_sin;     // [length/time^2] downslope gravity where the particle stands
  const Real* g_cos;     // [length/time^2] normal gravity there
  const Real* factor;    // quenched friction factor there
  const Real* box_x_lo;  // [length] box within which the above stay the same
  const Real* box_x_hi;
  const Real* box_y_lo;
  const Real* box_y_hi;
};

// The particles a pass touches: ids[0..count) ascending, or all of first..first+count-1 when
// ids is null.
struct MoverSet {
  const int* ids;
  int count;
  int first = 0;
};

// The passes cut their movers into blocks of this many (a multiple of every lane count), one
// task each on the workers when given. A block's sums are added as LaneSums; the blocks' totals
// are added in block order, so sums over more than one block differ in the last bits from one
// long LaneSums, and are the same for any number of threads.
inline constexpr int kMoverBlock = 4096;

// The first half of a velocity Verlet sub-step: v += (F^(a)/M - mu_d g cos(alpha) v_hat)
// half_step (Eqs. 10-12; friction stops a particle rather than reversing it; dynamic_friction
// is mu_d before the local factor), then r += v step (Eq. 13). Writes to look, ascending, the
// movers that left [0, length) x [0, width) or their surface box (every mover when
// look_at_all), and returns how many. With `in_block`, each block's task hands its looks to
// in_block(looks, count) right after its pass, which keeps at the front, in order, those that
// still need a look of the caller's and returns how many; only those are written to look.
using BlockLooks = std::function<int(int* looks, int count)>;
int kick_and_drift(const MotionArrays& arrays, MoverSet movers, Real dynamic_friction,
                   Real half_step, Real step, Real length, Real width, bool look_at_all,
                   int* look, Workers* workers = nullptr, const BlockLooks& in_block = {});

// Sums over movers, added in the order of the SIMD lanes on every path: the k-th mover of the
// pass into partial sum k mod 4, then (p0 + p1) + (p2 + p3). Four short chains of additions
// instead of one long one, and the same bits whichever path runs.
struct LaneSums {
  Real part[4] = {0, 0, 0, 0};
  void add(int k, Real value) { part[k & 3] += value; }
  [[nodiscard]] Real total() const { return (part[0] + part[1]) + (part[2] + part[3]); }
};

// Largest |v|^2 and |F^(a)/M|^2 over the movers (0 if none), for the sub-step bound; the
// acceleration is F^(a) times the inverse mass.
struct MotionBound {
  Real max_speed2 = 0;         // [length^2/time^2]
  Real max_acceleration2 = 0;  // [length^2/time^4]
};
[[nodiscard]] MotionBound motion_bound(const MotionArrays& arrays, MoverSet movers,
                                       Workers* workers = nullptr);

// Called in a block's task before its pass, with the block's first id and its size, when the
// movers are a range of ids (MoverSet::ids null): work on the block's own data that the pass
// reads, done on the core that reads it next.
using BlockStart = std::function<void(int first, int count)>;

// The second half kick of a sub-step with what follows it read off in the same pass: the bound
// for the next sub-step, the movers' kinetic energy and summed speed (added as LaneSums), and
// how many are not faster than the stopping threshold.
struct KickSummary {
  MotionBound bound;
  Real kinetic_energy = 0;  // [mass length^2/time^2] sum of (m + w) v^2 / 2
  Real speed_sum = 0;       // [length/time] sum of |v|
  int slow = 0;             // movers without |v|^2 >= velocity_threshold^2
};
[[nodiscard]] KickSummary half_kick_and_summarise(const MotionArrays& arrays, MoverSet movers,
                                                  Real dynamic_friction, Real half_step,
                                                  Real velocity_threshold2,
                                                  Workers* workers = nullptr,
                                                  const BlockStart& before_block = {});

// sum over k in [0, count) of value(k), added as kick_and_summarise adds its sums: LaneSums
// within blocks of kMoverBlock, the blocks' totals in order.
template <class Fn>
[[nodiscard]] Real blocked_sum(int count, Fn&& value) {
  Real total = 0;
  for (int from = 0; from < count; from += kMoverBlock) {
    LaneSums block;
    const int to = count - from < kMoverBlock ? count : from + kMoverBlock;
    for (int k = from; k < to; ++k) block.add(k - from, value(k));
    total = from == 0 ? block.total() : total + block.total();
  }
  return total;
}

}  // namespace rainslide::engine
