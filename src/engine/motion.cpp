// The sub-step passes of motion.hpp, written once per lane type (Real, 2 or 4 lanes).
#include "engine/motion.hpp"

#include <algorithm>
#include <type_traits>
#include <vector>

#include "engine/simd.hpp"

namespace rainslide::engine {
namespace {

using simd::load;
using simd::select;
using simd::splat;
using simd::store;
using simd::Vec2;
using simd::Vec4;

// Lane values of arrays[ids...]: contiguous for vectors, one element for Real.
template <class T>
[[gnu::always_inline]] inline T at(const Real* a, int i) {
  return load<T>(a + i);
}

template <class T, bool kFriction>
[[gnu::always_inline]] inline void half_kick_at(const MotionArrays& m, int i, Real mu_d,
                                                Real half_step) {
  const T inverse_mass = at<T>(m.inverse_mass, i);
  T ux = at<T>(m.vx, i) + (at<T>(m.g_sin, i) + at<T>(m.fx, i) * inverse_mass) * half_step;
  T uy = at<T>(m.vy, i) + at<T>(m.fy, i) * inverse_mass * half_step;
  if constexpr (kFriction) {
    const T speed = simd::lane_sqrt(ux * ux + uy * uy);
    const T friction_dv = mu_d * at<T>(m.factor, i) * at<T>(m.g_cos, i) * half_step;
    const T keep = select(speed > friction_dv, 1.0 - friction_dv / speed, splat<T>(0));
    ux *= keep;
    uy *= keep;
  }
  store(m.vx + i, ux);
  store(m.vy + i, uy);
}

template <class T>
[[gnu::always_inline]] inline int drift_at(const MotionArrays& m, int i, Real step, Real length,
                                           Real width, bool look_at_all, int* look, int count) {
  const T nx = at<T>(m.x, i) + at<T>(m.vx, i) * step;
  const T ny = at<T>(m.y, i) + at<T>(m.vy, i) * step;
  store(m.x + i, nx);
  store(m.y + i, ny);
  const T zero = splat<T>(0);
  using simd::both;
  const auto inside = both(both(nx >= zero, nx < splat<T>(length)),
                           both(ny >= zero, ny < splat<T>(width)));
  const auto same_box = both(both(nx >= at<T>(m.box_x_lo, i), nx < at<T>(m.box_x_hi, i)),
                             both(ny >= at<T>(m.box_y_lo, i), ny < at<T>(m.box_y_hi, i)));
  const auto stays = both(inside, same_box);
  if (!look_at_all && simd::all_set(stays)) return count;  // nearly always, in a gas
  for (int k = 0; k < simd::kLanes<T>; ++k) {  // branch-free compaction
    look[count] = i + k;
    count += !simd::lane_set(stays, k) || look_at_all;
  }
  return count;
}

template <class T>
[[gnu::always_inline]] inline void bound_at(const MotionArrays& m, int i, T& max_v2, T& max_a2) {
  const T vx = at<T>(m.vx, i), vy = at<T>(m.vy, i);
  const T inverse_mass = at<T>(m.inverse_mass, i);
  const T ax = at<T>(m.g_sin, i) + at<T>(m.fx, i) * inverse_mass;  // F^(a) / M, Eqs. 3-4
  const T ay = at<T>(m.fy, i) * inverse_mass;
  const T v2 = vx * vx + vy * vy;
  const T a2 = ax * ax + ay * ay;
  // As std::max(max, value): a NaN value never replaces the running maximum.
  max_v2 = select(max_v2 < v2, v2, max_v2);
  max_a2 = select(max_a2 < a2, a2, max_a2);
}

// The sums' accumulators of one pass: lanes k mod 4 of LaneSums as one 4-lane vector, or (SSE2)
// as two 2-lane vectors for lanes 0-1 and 2-3; scalars (the tail, listed movers) go straight
// into the LaneSums after the vectors are folded in, so each partial keeps its order.
template <class V>
struct SumLanes {
  static constexpr int kHalves = simd::kLanes<V> == 4 ? 1 : 2;
  V kinetic[kHalves], speed[kHalves];
  SumLanes() {
    for (int h = 0; h < kHalves; ++h) kinetic[h] = speed[h] = splat<V>(0);
  }
  [[gnu::always_inline]] void add(int k, V kinetic_k, V speed_k) {
    const int h = kHalves == 1 ? 0 : (k >> 1) & 1;
    kinetic[h] += kinetic_k;
    speed[h] += speed_k;
  }
  void fold_into(LaneSums& kinetic_sums, LaneSums& speed_sums) const {
    for (int h = 0; h < kHalves; ++h) {
      for (int l = 0; l < simd::kLanes<V>; ++l) {
        kinetic_sums.part[h * 2 + l] += kinetic[h][l];
        speed_sums.part[h * 2 + l] += speed[h][l];
      }
    }
  }
};

template <class T, bool kFriction, class Sums>
[[gnu::always_inline]] inline void kick_summary_at(const MotionArrays& m, int i, int k, Real mu_d,
                                                   Real half_step, Real v2_threshold,
                                                   T& max_v2, T& max_a2, Sums& sums, int& slow) {
  half_kick_at<T, kFriction>(m, i, mu_d, half_step);
  bound_at<T>(m, i, max_v2, max_a2);
  const T vx = at<T>(m.vx, i), vy = at<T>(m.vy, i);
  const T v2 = vx * vx + vy * vy;
  const T kinetic = 0.5 * at<T>(m.total_mass, i) * v2;
  const T speed = simd::lane_sqrt(v2);
  sums.add(k, kinetic, speed);
  const auto fast = v2 >= splat<T>(v2_threshold);
  for (int l = 0; l < simd::kLanes<T>; ++l) slow += !simd::lane_set(fast, l);
}

// fn.template operator()<T>(i, k) over the movers, i the id and k its place in the pass: vectors
// of V over 0..n-1 when ids is null (then a scalar tail; k = i), one id at a time otherwise.
template <class V, class Fn>
[[gnu::always_inline]] inline void over_movers(MoverSet movers, Fn&& fn) {
  if (movers.ids != nullptr) {
    for (int k = 0; k < movers.count; ++k) fn.template operator()<Real>(movers.ids[k], k);
    return;
  }
  constexpr int kW = simd::kLanes<V>;
  const int first = movers.first, end = movers.first + movers.count;
  int i = first;
  for (; i + kW <= end; i += kW) fn.template operator()<V>(i, i - first);
  for (; i < end; ++i) fn.template operator()<Real>(i, i - first);
}

template <class V>
[[gnu::always_inline]] inline int kick_and_drift_impl(const MotionArrays& arrays,
                                                      MoverSet movers, Real mu_d, Real half_step,
                                                      Real step, Real length, Real width,
                                                      bool look_at_all, int* look) {
  const MotionArrays m = arrays;  // a local copy: the stores cannot alias its pointers
  int count = 0;
  const auto run = [&](auto friction) __attribute__((always_inline)) {
    constexpr bool kFriction = decltype(friction)::value;
    over_movers<V>(movers, [&]<class T>(int i, int) __attribute__((always_inline)) {
      half_kick_at<T, kFriction>(m, i, mu_d, half_step);
      count = drift_at<T>(m, i, step, length, width, look_at_all, look, count);
    });
  };
  if (mu_d > 0) run(std::true_type{});
  else run(std::false_type{});
  return count;
}

template <class V>
[[gnu::always_inline]] inline MotionBound bound_impl(const MotionArrays& arrays,
                                                     MoverSet movers) {
  const MotionArrays m = arrays;
  V wide_v2 = splat<V>(0), wide_a2 = splat<V>(0);
  Real v2 = 0, a2 = 0;
  over_movers<V>(movers, [&]<class T>(int i, int) __attribute__((always_inline)) {
    if constexpr (simd::kLanes<T> == 1) bound_at<Real>(m, i, v2, a2);
    else bound_at<V>(m, i, wide_v2, wide_a2);
  });
  for (int k = 0; k < simd::kLanes<V>; ++k) {
    v2 = v2 < wide_v2[k] ? wide_v2[k] : v2;
    a2 = a2 < wide_a2[k] ? wide_a2[k] : a2;
  }
  return {v2, a2};
}

template <class V>
[[gnu::always_inline]] inline KickSummary kick_summary_impl(const MotionArrays& arrays,
                                                            MoverSet movers, Real mu_d,
                                                            Real half_step, Real v2_threshold) {
  const MotionArrays m = arrays;  // a local copy: the stores cannot alias its pointers
  KickSummary sum;
  V wide_v2 = splat<V>(0), wide_a2 = splat<V>(0);
  Real v2 = 0, a2 = 0;
  SumLanes<V> wide_sums;
  LaneSums kinetic, speed;
  struct Scalars {  // the tail and listed movers: straight into the LaneSums
    LaneSums& kinetic;
    LaneSums& speed;
    [[gnu::always_inline]] void add(int k, Real kinetic_k, Real speed_k) {
      kinetic.add(k, kinetic_k);
      speed.add(k, speed_k);
    }
  } scalar_sums{kinetic, speed};
  bool folded = false;
  const auto run = [&](auto friction) __attribute__((always_inline)) {
    constexpr bool kFriction = decltype(friction)::value;
    over_movers<V>(movers, [&]<class T>(int i, int k) __attribute__((always_inline)) {
      if constexpr (simd::kLanes<T> == 1) {
        if (!folded) {  // the vectors' terms come before the tail's in every partial
          wide_sums.fold_into(kinetic, speed);
          folded = true;
        }
        kick_summary_at<Real, kFriction>(m, i, k, mu_d, half_step, v2_threshold, v2, a2,
                                         scalar_sums, sum.slow);
      } else {
        kick_summary_at<V, kFriction>(m, i, k, mu_d, half_step, v2_threshold, wide_v2, wide_a2,
                                      wide_sums, sum.slow);
      }
    });
  };
  if (mu_d > 0) run(std::true_type{});
  else run(std::false_type{});
  if (!folded) wide_sums.fold_into(kinetic, speed);
  for (int k = 0; k < simd::kLanes<V>; ++k) {
    v2 = v2 < wide_v2[k] ? wide_v2[k] : v2;
    a2 = a2 < wide_a2[k] ? wide_a2[k] : a2;
  }
  sum.bound = {v2, a2};
  sum.kinetic_energy = kinetic.total();
  sum.speed_sum = speed.total();
  return sum;
}

#if RAINSLIDE_AVX2
[[gnu::target("avx2")]] KickSummary kick_summary_avx2(const MotionArrays& m, MoverSet movers,
                                                      Real mu_d, Real half_step,
                                                      Real v2_threshold) {
  return kick_summary_impl<Vec4>(m, movers, mu_d, half_step, v2_threshold);
}

[[gnu::target("avx2")]] int kick_and_drift_avx2(const MotionArrays& m, MoverSet movers,
                                                Real mu_d, Real half_step, Real step,
                                                Real length, Real width, bool look_at_all,
                                                int* look) {
  return kick_and_drift_impl<Vec4>(m, movers, mu_d, half_step, step, length, width, look_at_all,
                                   look);
}

[[gnu::target("avx2")]] MotionBound bound_avx2(const MotionArrays& m, MoverSet movers) {
  return bound_impl<Vec4>(m, movers);
}
#endif

}  // namespace

namespace {

// The movers' block b as a set of its own.
MoverSet block_of(MoverSet movers, int b) {
  const int from = b * kMoverBlock;
  const int count = std::min(kMoverBlock, movers.count - from);
  if (movers.ids != nullptr) return {movers.ids + from, count, 0};
  return {nullptr, count, movers.first + from};
}

int blocks_of(MoverSet movers) { return (movers.count + kMoverBlock - 1) / kMoverBlock; }

// fn(b) for every block, on the workers when given.
template <class Fn>
void over_blocks(MoverSet movers, Workers* workers, Fn&& fn) {
  const int blocks = blocks_of(movers);
  if (workers != nullptr && blocks > 1) workers->run(blocks, fn);
  else
    for (int b = 0; b < blocks; ++b) fn(b);
}

int kick_and_drift_block(const MotionArrays& arrays, MoverSet movers, Real dynamic_friction,
                         Real half_step, Real step, Real length, Real width, bool look_at_all,
                         int* look) {
#if RAINSLIDE_AVX2
  if (movers.ids == nullptr && simd::wide_available())
    return kick_and_drift_avx2(arrays, movers, dynamic_friction, half_step, step, length, width,
                               look_at_all, look);
#endif
  return kick_and_drift_impl<Vec2>(arrays, movers, dynamic_friction, half_step, step, length,
                                   width, look_at_all, look);
}

KickSummary kick_summary_block(const MotionArrays& arrays, MoverSet movers,
                               Real dynamic_friction, Real half_step, Real velocity_threshold2) {
#if RAINSLIDE_AVX2
  if (movers.ids == nullptr && simd::wide_available())
    return kick_summary_avx2(arrays, movers, dynamic_friction, half_step, velocity_threshold2);
#endif
  return kick_summary_impl<Vec2>(arrays, movers, dynamic_friction, half_step,
                                 velocity_threshold2);
}

MotionBound bound_block(const MotionArrays& arrays, MoverSet movers) {
#if RAINSLIDE_AVX2
  if (movers.ids == nullptr && simd::wide_available()) return bound_avx2(arrays, movers);
#endif
  return bound_impl<Vec2>(arrays, movers);
}

// As std::max, and order-free: a NaN never replaces the running maximum.
MotionBound larger(MotionBound a, const MotionBound& b) {
  a.max_speed2 = a.max_speed2 < b.max_speed2 ? b.max_speed2 : a.max_speed2;
  a.max_acceleration2 = a.max_acceleration2 < b.max_acceleration2 ? b.max_acceleration2
                                                                  : a.max_acceleration2;
  return a;
}

}  // namespace

int kick_and_drift(const MotionArrays& arrays, MoverSet movers, Real dynamic_friction,
                   Real half_step, Real step, Real length, Real width, bool look_at_all,
                   int* look, Workers* workers, const BlockLooks& in_block) {
  // Block b writes its looks from look + b * kMoverBlock (never more than its movers), then the
  // lists are closed up in block order: ascending, as one pass would write them.
  std::vector<int> looks(static_cast<std::size_t>(blocks_of(movers)), 0);
  over_blocks(movers, workers, [&](int b) {
    int* its_looks = look + b * kMoverBlock;
    const int count = kick_and_drift_block(arrays, block_of(movers, b), dynamic_friction,
                                           half_step, step, length, width, look_at_all, its_looks);
    looks[static_cast<std::size_t>(b)] = in_block ? in_block(its_looks, count) : count;
  });
  int count = looks.empty() ? 0 : looks[0];
  for (std::size_t b = 1; b < looks.size(); ++b) {
    std::copy_n(look + b * kMoverBlock, looks[b], look + count);
    count += looks[b];
  }
  return count;
}

KickSummary half_kick_and_summarise(const MotionArrays& arrays, MoverSet movers,
                                    Real dynamic_friction, Real half_step,
                                    Real velocity_threshold2, Workers* workers,
                                    const BlockStart& before_block) {
  const auto one_block = [&](MoverSet block) {
    if (before_block && block.ids == nullptr) before_block(block.first, block.count);
    return kick_summary_block(arrays, block, dynamic_friction, half_step, velocity_threshold2);
  };
  if (movers.count <= kMoverBlock) return one_block(movers);
  std::vector<KickSummary> parts(static_cast<std::size_t>(blocks_of(movers)));
  over_blocks(movers, workers,
              [&](int b) { parts[static_cast<std::size_t>(b)] = one_block(block_of(movers, b)); });
  KickSummary sum = parts[0];
  for (std::size_t b = 1; b < parts.size(); ++b) {
    sum.bound = larger(sum.bound, parts[b].bound);
    sum.kinetic_energy += parts[b].kinetic_energy;
    sum.speed_sum += parts[b].speed_sum;
    sum.slow += parts[b].slow;
  }
  return sum;
}

MotionBound motion_bound(const MotionArrays& arrays, MoverSet movers, Workers* workers) {
  if (movers.count <= kMoverBlock) return bound_block(arrays, movers);
  std::vector<MotionBound> parts(static_cast<std::size_t>(blocks_of(movers)));
  over_blocks(movers, workers, [&](int b) {
    parts[static_cast<std::size_t>(b)] = bound_block(arrays, block_of(movers, b));
  });
  MotionBound bound = parts[0];
  for (std::size_t b = 1; b < parts.size(); ++b) bound = larger(bound, parts[b]);
  return bound;
}

}  // namespace rainslide::engine
