// The per-particle passes of a sub-step (Eqs. 10-14): half kick, drift, and the bound on the
// sub-step. Each runs over a list of movers or, when everyone moves, over all particles with
// SIMD (AVX2 where the CPU has it); every path gives the same bits.
#pragma once

#include "engine/params.hpp"

namespace rainslide::engine {

// Views of the particle arrays the passes read and write, indexed by particle id.
struct MotionArrays {
  Real* x;
  Real* y;
  Real* vx;
  Real* vy;
  const Real* fx;        // [force] interaction force
  const Real* fy;
  const Real* dry_mass;  // [mass]
  const Real* water;     // [mass]
  const Real* g_sin;     // [length/time^2] downslope gravity where the particle stands
  const Real* g_cos;     // [length/time^2] normal gravity there
  const Real* factor;    // quenched friction factor there
  const Real* box_x_lo;  // [length] box within which the above stay the same
  const Real* box_x_hi;
  const Real* box_y_lo;
  const Real* box_y_hi;
};

// The particles a pass touches: ids[0..count) ascending, or all of 0..count-1 when ids is null.
struct MoverSet {
  const int* ids;
  int count;
};

// The first half of a velocity Verlet sub-step: v += (F^(a)/M - mu_d g cos(alpha) v_hat)
// half_step (Eqs. 10-12; friction stops a particle rather than reversing it; dynamic_friction
// is mu_d before the local factor), then r += v step (Eq. 13). Writes to look, ascending, the
// movers that left [0, length) x [0, width) or their surface box (every mover when
// look_at_all), and returns how many.
int kick_and_drift(const MotionArrays& arrays, MoverSet movers, Real dynamic_friction,
                   Real half_step, Real step, Real length, Real width, bool look_at_all,
                   int* look);

// Largest |v|^2 and |F^(a)/M|^2 over the movers (0 if none), for the sub-step bound.
struct MotionBound {
  Real max_speed2 = 0;         // [length^2/time^2]
  Real max_acceleration2 = 0;  // [length^2/time^4]
};
[[nodiscard]] MotionBound motion_bound(const MotionArrays& arrays, MoverSet movers);

// The second half kick of a sub-step with what follows it read off in the same pass: the bound
// for the next sub-step, the movers' kinetic energy and summed speed (added in id order, as a
// separate pass would), and how many are not faster than the stopping threshold.
struct KickSummary {
  MotionBound bound;
  Real kinetic_energy = 0;  // [mass length^2/time^2] sum of (m + w) v^2 / 2
  Real speed_sum = 0;       // [length/time] sum of |v|
  int slow = 0;             // movers without |v|^2 >= velocity_threshold^2
};
[[nodiscard]] KickSummary half_kick_and_summarise(const MotionArrays& arrays, MoverSet movers,
                                                  Real dynamic_friction, Real half_step,
                                                  Real velocity_threshold2);

}  // namespace rainslide::engine
