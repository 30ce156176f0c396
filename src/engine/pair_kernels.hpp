// The pair potentials of Eqs. 6-7, written once for a scalar or a SIMD vector of squared
// distances, so the vectorised pair loop and the scalar code compute the same bits per pair.
// Internal to the engine.
#pragma once

#include "engine/pair_potential.hpp"
#include "engine/simd.hpp"

namespace rainslide::engine::detail {

// Lennard-Jones 12-6: V = 4 eps (s^12 - s^6), s = sigma / R.
struct Kernel12_6 {
  Real sigma2, four_eps, twenty_four_eps, rc2, shift;
  template <class T>
  [[gnu::always_inline]] T energy(T r2) const {
    const T s2 = sigma2 / r2;
    const T s6 = s2 * s2 * s2;
    return four_eps * (s6 * s6 - s6) - shift;
  }
  // f(R)/R with f = -dV/dR.
  template <class T>
  [[gnu::always_inline]] T force_over_r(T r2) const {
    const T inverse_r2 = 1.0 / r2;
    const T s2 = sigma2 * inverse_r2;
    const T s6 = s2 * s2 * s2;
    return twenty_four_eps * (2.0 * s6 * s6 - s6) * inverse_r2;
  }
};

// The "2-1" form: V = 4 eps (s^2 - s).
struct Kernel2_1 {
  Real sigma, four_eps, rc2, shift;
  template <class T>
  [[gnu::always_inline]] T energy(T r2) const {
    const T s = sigma / simd::lane_sqrt(r2);
    return four_eps * (s * s - s) - shift;
  }
  template <class T>
  [[gnu::always_inline]] T force_over_r(T r2) const {
    const T s = sigma / simd::lane_sqrt(r2);
    return four_eps * (2.0 * s * s - s) / r2;
  }
};

// The kernel of p, energy shift included (valid for p.kind of the matching form).
inline Kernel12_6 kernel_12_6(const PairPotential& p) {
  Kernel12_6 k{p.sigma * p.sigma, 4 * p.epsilon, 24 * p.epsilon, p.cutoff * p.cutoff, 0};
  if (p.shift) k.shift = k.energy(k.rc2);
  return k;
}
inline Kernel2_1 kernel_2_1(const PairPotential& p) {
  Kernel2_1 k{p.sigma, 4 * p.epsilon, p.cutoff * p.cutoff, 0};
  if (p.shift) k.shift = k.energy(k.rc2);
  return k;
}

// Calls fn with the kernel of p.
template <class Fn>
auto with_kernel(const PairPotential& p, Fn&& fn) {
  if (p.kind == Potential::kLennardJones12_6) return fn(kernel_12_6(p));
  return fn(kernel_2_1(p));
}

}  // namespace rainslide::engine::detail
