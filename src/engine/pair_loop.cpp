// Vectorised pair loop (see pair_loop.hpp). GCC vector types carry the arithmetic; the same
// template is compiled for SSE2 (2 lanes) and, behind a CPU check, for AVX2 (4 lanes). No fused
// multiply-add anywhere (-ffp-contract=off), so each lane rounds as the scalar code would.
#include "engine/pair_loop.hpp"

#include <limits>

#include "engine/pair_kernels.hpp"
#include "engine/simd.hpp"

namespace rainslide::engine {
namespace {

using simd::select;
using simd::splat;
using simd::Vec2;
using simd::Vec4;

// Minimum image by comparison: the box is at least three reaches wide, so one period at most.
template <class V>
[[gnu::always_inline]] inline V minimum_image(V d, V period, V half) {
  return select(d > half, d - period, select(d < -half, d + period, d));
}

// Pairs' separations from (x, y)-interleaved positions, and forces back to interleaved
// storage. Lanes come out in an order of the transposes' choosing, the same for dx, dy and the
// forces, and each pair's force is added in list order: a's, then b's, pair after pair.
template <class V>
struct Interleaved;

template <>
struct Interleaved<Vec2> {  // two pairs
  [[gnu::always_inline]] static void separations(const Real* pos, const int* a, const int* b,
                                                 Vec2& dx, Vec2& dy) {
    const Vec2 d0 = simd::load<Vec2>(pos + b[0]) - simd::load<Vec2>(pos + a[0]);
    const Vec2 d1 = simd::load<Vec2>(pos + b[1]) - simd::load<Vec2>(pos + a[1]);
    dx = __builtin_shufflevector(d0, d1, 0, 2);
    dy = __builtin_shufflevector(d0, d1, 1, 3);
  }
  template <PairSides kSides>
  [[gnu::always_inline]] static void add_forces(Real* force, const int* a, const int* b, Vec2 tx,
                                                Vec2 ty) {
    add_pair<kSides>(force, a[0], b[0], __builtin_shufflevector(tx, ty, 0, 2));
    add_pair<kSides>(force, a[1], b[1], __builtin_shufflevector(tx, ty, 1, 3));
  }
  template <PairSides kSides>
  [[gnu::always_inline]] static void add_pair(Real* force, int a, int b, Vec2 t) {
    if constexpr (kSides != PairSides::kOnlyB)
      simd::store(force + a, simd::load<Vec2>(force + a) - t);
    if constexpr (kSides != PairSides::kOnlyA)
      simd::store(force + b, simd::load<Vec2>(force + b) + t);
  }
};

template <>
struct Interleaved<Vec4> {  // four pairs; lanes of dx, dy hold pairs 0, 2, 1, 3
  [[gnu::always_inline]] static Vec4 two(const Real* pos, int i, int j) {
    return __builtin_shufflevector(simd::load<Vec2>(pos + i), simd::load<Vec2>(pos + j),
                                   0, 1, 2, 3);
  }
  [[gnu::always_inline]] static void separations(const Real* pos, const int* a, const int* b,
                                                 Vec4& dx, Vec4& dy) {
    const Vec4 d01 = two(pos, b[0], b[1]) - two(pos, a[0], a[1]);  // dx0 dy0 dx1 dy1
    const Vec4 d23 = two(pos, b[2], b[3]) - two(pos, a[2], a[3]);  // dx2 dy2 dx3 dy3
    dx = __builtin_shufflevector(d01, d23, 0, 4, 2, 6);
    dy = __builtin_shufflevector(d01, d23, 1, 5, 3, 7);
  }
  template <PairSides kSides>
  [[gnu::always_inline]] static void add_forces(Real* force, const int* a, const int* b, Vec4 tx,
                                                Vec4 ty) {
    const Vec4 t01 = __builtin_shufflevector(tx, ty, 0, 4, 2, 6);  // tx0 ty0 tx1 ty1
    const Vec4 t23 = __builtin_shufflevector(tx, ty, 1, 5, 3, 7);  // tx2 ty2 tx3 ty3
    using Two = Interleaved<Vec2>;
    Two::add_pair<kSides>(force, a[0], b[0], __builtin_shufflevector(t01, t01, 0, 1));
    Two::add_pair<kSides>(force, a[1], b[1], __builtin_shufflevector(t01, t01, 2, 3));
    Two::add_pair<kSides>(force, a[2], b[2], __builtin_shufflevector(t23, t23, 0, 1));
    Two::add_pair<kSides>(force, a[3], b[3], __builtin_shufflevector(t23, t23, 2, 3));
  }
};

template <class V, bool kPeriodicX, bool kPeriodicY, PairSides kSides, class Kernel>
[[gnu::always_inline]] inline Real pair_blocks(const Kernel& kernel, const Domain& domain,
                                               const PairList& pairs, const Real* position,
                                               Real* force) {
  constexpr int kW = simd::kLanes<V>;
  const V length = splat<V>(domain.length), width = splat<V>(domain.width);
  const V half_length = splat<V>(domain.length / 2), half_width = splat<V>(domain.width / 2);
  const V rc2 = splat<V>(kernel.rc2), zero = splat<V>(0);
  // Locals: the force stores could alias the list's fields.
  const int* pair_a = pairs.a;
  const int* pair_b = pairs.b;
  const std::size_t count = pairs.count;
  V closest = splat<V>(std::numeric_limits<Real>::infinity());
  for (std::size_t p = 0; p < count; p += kW) {
    V dx, dy;
    Interleaved<V>::separations(position, pair_a + p, pair_b + p, dx, dy);
    if constexpr (kPeriodicX) dx = minimum_image(dx, length, half_length);
    if constexpr (kPeriodicY) dy = minimum_image(dy, width, half_width);
    const V r2 = dx * dx + dy * dy;
    closest = select(r2 < closest, r2, closest);
    // Masked, not branched: about 40 % of list pairs lie in the skin, unpredictably. Those are
    // at r >= cutoff > 0, so evaluating the kernel there is harmless.
    const V f = select(r2 < rc2, kernel.force_over_r(r2), zero);
    Interleaved<V>::template add_forces<kSides>(force, pair_a + p, pair_b + p, f * dx, f * dy);
  }
  Real smallest = closest[0];
  for (int k = 1; k < kW; ++k) smallest = closest[k] < smallest ? closest[k] : smallest;
  return smallest;
}

// The periodic edges are only ever seen with both sides added (the list across them is
// summed by one thread), so the split sides are compiled for open edges only.
template <class V, PairSides kSides, class Kernel>
[[gnu::always_inline]] inline Real pair_blocks_any_edges(const Kernel& kernel,
                                                         const Domain& domain,
                                                         const PairList& pairs,
                                                         const Real* position, Real* force) {
  if constexpr (kSides == PairSides::kBoth) {
    if (domain.periodic_x && domain.periodic_y)
      return pair_blocks<V, true, true, kSides>(kernel, domain, pairs, position, force);
    if (domain.periodic_x)
      return pair_blocks<V, true, false, kSides>(kernel, domain, pairs, position, force);
    if (domain.periodic_y)
      return pair_blocks<V, false, true, kSides>(kernel, domain, pairs, position, force);
  }
  return pair_blocks<V, false, false, kSides>(kernel, domain, pairs, position, force);
}

template <class V, PairSides kSides>
[[gnu::always_inline]] inline Real pair_blocks_kernel(const PairPotential& potential,
                                                      const Domain& domain, const PairList& pairs,
                                                      const Real* position, Real* force) {
  if (potential.kind == Potential::kLennardJones12_6)
    return pair_blocks_any_edges<V, kSides>(detail::kernel_12_6(potential), domain, pairs,
                                            position, force);
  return pair_blocks_any_edges<V, kSides>(detail::kernel_2_1(potential), domain, pairs, position,
                                          force);
}

template <class V>
[[gnu::always_inline]] inline Real pair_blocks_any(const PairPotential& potential,
                                                   const Domain& domain, const PairList& pairs,
                                                   const Real* position, Real* force,
                                                   PairSides sides) {
  switch (sides) {
    case PairSides::kOnlyA:
      return pair_blocks_kernel<V, PairSides::kOnlyA>(potential, domain, pairs, position, force);
    case PairSides::kOnlyB:
      return pair_blocks_kernel<V, PairSides::kOnlyB>(potential, domain, pairs, position, force);
    case PairSides::kBoth:
      break;
  }
  return pair_blocks_kernel<V, PairSides::kBoth>(potential, domain, pairs, position, force);
}

Real pair_forces_baseline(const PairPotential& potential, const Domain& domain,
                          const PairList& pairs, const Real* position, Real* force,
                          PairSides sides) {
  return pair_blocks_any<Vec2>(potential, domain, pairs, position, force, sides);
}

#if RAINSLIDE_AVX2
[[gnu::target("avx2")]] Real pair_forces_avx2(const PairPotential& potential,
                                              const Domain& domain, const PairList& pairs,
                                              const Real* position, Real* force,
                                              PairSides sides) {
  return pair_blocks_any<Vec4>(potential, domain, pairs, position, force, sides);
}
#endif

}  // namespace

bool wide_simd_available() { return simd::wide_available(); }

Real accumulate_pair_forces(const PairPotential& potential, const Domain& domain,
                            const PairList& pairs, const Real* position, Real* force,
                            SimdPath path, PairSides sides) {
#if RAINSLIDE_AVX2
  if (path == SimdPath::kAuto && wide_simd_available())
    return pair_forces_avx2(potential, domain, pairs, position, force, sides);
#endif
  (void)path;
  return pair_forces_baseline(potential, domain, pairs, position, force, sides);
}

Real pair_energy(const PairPotential& potential, const Domain& domain, const PairList& pairs,
                 const Real* position) {
  return detail::with_kernel(potential, [&](const auto& kernel) {
    Real energy = 0;
    for (std::size_t p = 0; p < pairs.count; ++p) {
      const int a = pairs.a[p], b = pairs.b[p];
      Real dx = position[b] - position[a];
      Real dy = position[b + 1] - position[a + 1];
      if (domain.periodic_x) {
        if (dx > domain.length / 2) dx -= domain.length;
        else if (dx < -domain.length / 2) dx += domain.length;
      }
      if (domain.periodic_y) {
        if (dy > domain.width / 2) dy -= domain.width;
        else if (dy < -domain.width / 2) dy += domain.width;
      }
      const Real r2 = dx * dx + dy * dy;
      if (r2 < kernel.rc2) energy += kernel.energy(r2);
    }
    return energy;
  });
}

}  // namespace rainslide::engine
