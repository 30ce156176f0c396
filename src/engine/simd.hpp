// Small SIMD vocabulary on GCC vector types, for loops written once for a scalar (Real) or a
// vector of lanes. Lane by lane the operations are the scalar ones (no fused multiply-add under
// -ffp-contract=off), so a loop compiled for 2 or 4 lanes gives the scalar loop's bits.
// Internal to the engine.
#pragma once

#include <cmath>
#include <cstring>
#include <type_traits>

#include "engine/params.hpp"

// 4-lane helpers are only ever inlined into AVX2 functions, so no AVX vector crosses a call
// compiled without AVX; GCC warns about that ABI regardless.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rainslide::engine::simd {

using Vec2 = double __attribute__((vector_size(16)));  // SSE2 on every x86-64, NEON on ARM
using Vec4 = double __attribute__((vector_size(32)));  // AVX2, behind a CPU check (x86)

template <class T>
constexpr int kLanes = std::is_floating_point_v<T> ? 1 : static_cast<int>(sizeof(T) / sizeof(Real));

// The AVX2 paths exist on x86 only. Elsewhere, or with -DRAINSLIDE_NO_AVX2 (which CMake sets
// for RAINSLIDE_AVX2=OFF), the 2-lane code runs alone: GCC maps it to NEON on ARM.
#if (defined(__x86_64__) || defined(__i386__)) && !defined(RAINSLIDE_NO_AVX2)
#define RAINSLIDE_AVX2 1
#else
#define RAINSLIDE_AVX2 0
#endif

// Whether this CPU runs the AVX2 functions.
[[nodiscard]] inline bool wide_available() {
#if RAINSLIDE_AVX2
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0;
#else
  return false;
#endif
}

template <class T>
[[gnu::always_inline]] inline T splat(Real s) {
  if constexpr (kLanes<T> == 1) {
    return s;
  } else {
    T v;
    for (int k = 0; k < kLanes<T>; ++k) v[k] = s;
    return v;
  }
}

template <class T>
[[gnu::always_inline]] inline T load(const Real* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

template <class T>
[[gnu::always_inline]] inline void store(Real* p, T v) {
  std::memcpy(p, &v, sizeof(T));
}

// m ? x : y per lane; m is a bool (scalar) or a vector comparison result (all bits or none).
[[gnu::always_inline]] inline Real select(bool m, Real x, Real y) { return m ? x : y; }
template <class M, class V>
[[gnu::always_inline]] inline V select(M m, V x, V y) {
  return reinterpret_cast<V>((m & reinterpret_cast<M>(x)) | (~m & reinterpret_cast<M>(y)));
}

// Lane-wise "and" of comparison results; for vectors without branches.
[[gnu::always_inline]] inline bool both(bool a, bool b) { return a && b; }
template <class M>
[[gnu::always_inline]] inline M both(M a, M b) {
  return a & b;
}

// Whether lane k of a comparison result is set.
[[gnu::always_inline]] inline bool lane_set(bool m, int) { return m; }
template <class M>
[[gnu::always_inline]] inline bool lane_set(M m, int k) {
  return m[k] != 0;
}

// Whether every lane of a comparison result is set.
[[gnu::always_inline]] inline bool all_set(bool m) { return m; }
template <class M>
[[gnu::always_inline]] inline bool all_set(M m) {
  auto all = m[0];
  for (int k = 1; k < static_cast<int>(sizeof(M) / sizeof(m[0])); ++k) all &= m[k];
  return all != 0;
}

// sqrt per lane (GCC vectors have none); needs -fno-math-errno to stay a plain instruction.
template <class T>
[[gnu::always_inline]] inline T lane_sqrt(T v) {
  if constexpr (kLanes<T> == 1) {
    return std::sqrt(v);
  } else {
    T out = v;
    for (int k = 0; k < kLanes<T>; ++k) out[k] = std::sqrt(v[k]);
    return out;
  }
}

}  // namespace rainslide::engine::simd
