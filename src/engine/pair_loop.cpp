// Vectorised pair loop (see pair_loop.hpp). GCC vector types carry the arithmetic; the same
// template is compiled for SSE2 (2 lanes) and, behind a CPU check, for AVX2 (4 lanes). No fused
// multiply-add anywhere (-ffp-contract=off), so each lane rounds as the scalar code would.
#include "engine/pair_loop.hpp"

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

template <class V, bool kPeriodicX, bool kPeriodicY, class Kernel>
[[gnu::always_inline]] inline void pair_blocks(const Kernel& kernel, const Domain& domain,
                                               const PairList& pairs, const Real* px,
                                               const Real* py, Real* fx, Real* fy) {
  constexpr int kW = simd::kLanes<V>;
  const V length = splat<V>(domain.length), width = splat<V>(domain.width);
  const V half_length = splat<V>(domain.length / 2), half_width = splat<V>(domain.width / 2);
  const V rc2 = splat<V>(kernel.rc2), zero = splat<V>(0);
  const int* pa = pairs.a;
  const int* pb = pairs.b;
  for (std::size_t p = 0; p < pairs.count; p += kW) {
    V xa, ya, xb, yb;
    for (int k = 0; k < kW; ++k) {
      xa[k] = px[pa[p + k]];
      ya[k] = py[pa[p + k]];
      xb[k] = px[pb[p + k]];
      yb[k] = py[pb[p + k]];
    }
    V dx = xb - xa, dy = yb - ya;
    if constexpr (kPeriodicX) dx = minimum_image(dx, length, half_length);
    if constexpr (kPeriodicY) dy = minimum_image(dy, width, half_width);
    const V r2 = dx * dx + dy * dy;
    // Masked, not branched: about 40 % of list pairs lie in the skin, unpredictably. Those are
    // at r >= cutoff > 0, so evaluating the kernel there is harmless.
    const V f = select(r2 < rc2, kernel.force_over_r(r2), zero);
    const V tx = f * dx, ty = f * dy;
    for (int k = 0; k < kW; ++k) {
      fx[pa[p + k]] -= tx[k];
      fy[pa[p + k]] -= ty[k];
      fx[pb[p + k]] += tx[k];
      fy[pb[p + k]] += ty[k];
    }
  }
}

template <class V, class Kernel>
[[gnu::always_inline]] inline void pair_blocks_any_edges(const Kernel& kernel,
                                                         const Domain& domain,
                                                         const PairList& pairs, const Real* px,
                                                         const Real* py, Real* fx, Real* fy) {
  if (domain.periodic_x && domain.periodic_y)
    pair_blocks<V, true, true>(kernel, domain, pairs, px, py, fx, fy);
  else if (domain.periodic_x)
    pair_blocks<V, true, false>(kernel, domain, pairs, px, py, fx, fy);
  else if (domain.periodic_y)
    pair_blocks<V, false, true>(kernel, domain, pairs, px, py, fx, fy);
  else
    pair_blocks<V, false, false>(kernel, domain, pairs, px, py, fx, fy);
}

template <class V>
[[gnu::always_inline]] inline void pair_blocks_any(const PairPotential& potential,
                                                   const Domain& domain, const PairList& pairs,
                                                   const Real* px, const Real* py, Real* fx,
                                                   Real* fy) {
  if (potential.kind == Potential::kLennardJones12_6)
    pair_blocks_any_edges<V>(detail::kernel_12_6(potential), domain, pairs, px, py, fx, fy);
  else
    pair_blocks_any_edges<V>(detail::kernel_2_1(potential), domain, pairs, px, py, fx, fy);
}

void pair_forces_baseline(const PairPotential& potential, const Domain& domain,
                          const PairList& pairs, const Real* px, const Real* py, Real* fx,
                          Real* fy) {
  pair_blocks_any<Vec2>(potential, domain, pairs, px, py, fx, fy);
}

[[gnu::target("avx2")]] void pair_forces_avx2(const PairPotential& potential,
                                              const Domain& domain, const PairList& pairs,
                                              const Real* px, const Real* py, Real* fx,
                                              Real* fy) {
  pair_blocks_any<Vec4>(potential, domain, pairs, px, py, fx, fy);
}

}  // namespace

bool wide_simd_available() { return simd::wide_available(); }

void accumulate_pair_forces(const PairPotential& potential, const Domain& domain,
                            const PairList& pairs, const Real* px, const Real* py, Real* fx,
                            Real* fy, SimdPath path) {
  if (path == SimdPath::kAuto && wide_simd_available())
    pair_forces_avx2(potential, domain, pairs, px, py, fx, fy);
  else
    pair_forces_baseline(potential, domain, pairs, px, py, fx, fy);
}

Real pair_energy(const PairPotential& potential, const Domain& domain, const PairList& pairs,
                 const Real* px, const Real* py) {
  return detail::with_kernel(potential, [&](const auto& kernel) {
    Real energy = 0;
    for (std::size_t p = 0; p < pairs.count; ++p) {
      Real dx = px[pairs.b[p]] - px[pairs.a[p]];
      Real dy = py[pairs.b[p]] - py[pairs.a[p]];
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
