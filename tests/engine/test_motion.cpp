// The sub-step passes (motion.hpp): the SIMD pass over everyone equals the pass over a list of
// movers bit for bit, and both equal Eqs. 10-13 written out by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <vector>

#include "engine/motion.hpp"
#include "engine/rng.hpp"

using namespace rainslide;
using engine::Real;

namespace {

// Arrays for n particles with random state; friction factors and a few stopped particles.
struct State {
  std::vector<Real> x, y, vx, vy, fx, fy, dry, water, g_sin, g_cos, factor, lo_x, hi_x, lo_y, hi_y;
  explicit State(int n, std::uint64_t seed) {
    engine::Rng rng(seed);
    for (auto* a : {&x, &y, &vx, &vy, &fx, &fy, &dry, &water, &g_sin, &g_cos, &factor, &lo_x, &hi_x,
                    &lo_y, &hi_y})
      a->resize(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = 10 * rng.uniform();
      y[i] = 5 * rng.uniform();
      vx[i] = i % 7 == 0 ? 0 : 2 * rng.uniform() - 1;  // some at rest: friction must not reverse
      vy[i] = i % 7 == 0 ? 0 : 2 * rng.uniform() - 1;
      fx[i] = 0.02 * rng.uniform() - 0.01;
      fy[i] = 0.02 * rng.uniform() - 0.01;
      dry[i] = 1e-3 * (1 + rng.uniform());
      water[i] = 1e-3 * rng.uniform();
      g_sin[i] = 3.7;
      g_cos[i] = 9.1;
      factor[i] = 0.5 + rng.uniform();
      lo_x[i] = std::floor(x[i]);
      hi_x[i] = lo_x[i] + 1;
      lo_y[i] = std::floor(y[i]);
      hi_y[i] = lo_y[i] + 1;
    }
  }
  engine::MotionArrays arrays() {
    return {x.data(),     y.data(),     vx.data(),     vy.data(),     fx.data(),
            fy.data(),    dry.data(),   water.data(),  g_sin.data(),  g_cos.data(),
            factor.data(), lo_x.data(), hi_x.data(),   lo_y.data(),   hi_y.data()};
  }
};

}  // namespace

TEST_CASE("half kick: the pass over everyone equals the listed pass and Eqs. 10-12") {
  const int n = 103;  // not a multiple of the lane count: the scalar tail runs too
  for (Real mu_d : {0.0, 0.4}) {
    State dense(n, 5), listed(n, 5), by_hand(n, 5);
    std::vector<int> ids(n);
    std::iota(ids.begin(), ids.end(), 0);
    const Real h = 0.004;
    engine::half_kick(dense.arrays(), {nullptr, n}, mu_d, h);
    engine::half_kick(listed.arrays(), {ids.data(), n}, mu_d, h);
    int differing = 0, reversed = 0;
    for (int i = 0; i < n; ++i) {
      differing += dense.vx[i] != listed.vx[i] || dense.vy[i] != listed.vy[i];
      const State& s = by_hand;
      const Real m = s.dry[i] + s.water[i];
      Real ux = s.vx[i] + (s.g_sin[i] + s.fx[i] / m) * h, uy = s.vy[i] + s.fy[i] / m * h;
      const Real speed = std::hypot(ux, uy), dv = mu_d * s.factor[i] * s.g_cos[i] * h;
      const Real keep = speed > dv ? 1 - dv / speed : 0;
      CHECK(dense.vx[i] == Approx(ux * keep).margin(1e-15));
      CHECK(dense.vy[i] == Approx(uy * keep).margin(1e-15));
      reversed += ux * dense.vx[i] < 0 || uy * dense.vy[i] < 0;
    }
    CAPTURE(mu_d);
    CHECK(differing == 0);
    CHECK(reversed == 0);
  }
}

TEST_CASE("drift and the sub-step bound: the pass over everyone equals the listed pass") {
  const int n = 97;
  State dense(n, 9), listed(n, 9);
  std::vector<int> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  std::vector<unsigned char> look_dense(n), look_listed(n);
  const Real step = 0.3;
  const int set_dense = engine::drift(dense.arrays(), {nullptr, n}, step, 10, 5, false, look_dense.data());
  const int set_listed = engine::drift(listed.arrays(), {ids.data(), n}, step, 10, 5, false, look_listed.data());
  CHECK(set_dense == set_listed);
  int expected_set = 0, differing = 0;
  State start(n, 9);
  for (int i = 0; i < n; ++i) {
    differing += dense.x[i] != listed.x[i] || dense.y[i] != listed.y[i] || look_dense[i] != look_listed[i];
    CHECK(dense.x[i] == start.x[i] + start.vx[i] * step);  // Eq. 13
    const Real x = dense.x[i], y = dense.y[i];
    const bool stays = x >= 0 && x < 10 && y >= 0 && y < 5 && x >= start.lo_x[i] &&
                       x < start.hi_x[i] && y >= start.lo_y[i] && y < start.hi_y[i];
    CHECK(look_dense[i] == (stays ? 0 : 1));
    expected_set += !stays;
  }
  CHECK(differing == 0);
  CHECK(set_dense == expected_set);
  CHECK(expected_set > 0);
  CHECK(engine::drift(dense.arrays(), {nullptr, n}, 0, 10, 5, true, look_dense.data()) == n);

  const engine::MotionBound a = engine::motion_bound(dense.arrays(), {nullptr, n});
  const engine::MotionBound b = engine::motion_bound(dense.arrays(), {ids.data(), n});
  Real v2 = 0, a2 = 0;  // brute force over the same state
  for (int i = 0; i < n; ++i) {
    const Real m = dense.dry[i] + dense.water[i];
    const Real ax = m * dense.g_sin[i] + dense.fx[i];
    v2 = std::max(v2, dense.vx[i] * dense.vx[i] + dense.vy[i] * dense.vy[i]);
    a2 = std::max(a2, (ax * ax + dense.fy[i] * dense.fy[i]) / (m * m));
  }
  CHECK(a.max_speed2 == v2);
  CHECK(a.max_acceleration2 == a2);
  CHECK(b.max_speed2 == v2);
  CHECK(b.max_acceleration2 == a2);
}
