// The sub-step passes (motion.hpp): the SIMD pass over everyone equals the pass over a list of
// movers bit for bit, and both equal Eqs. 10-13 and the sums written out by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

#include "engine/motion.hpp"
#include "engine/rng.hpp"

using namespace rainslide;
using engine::Real;

namespace {

// Arrays for n particles with random state; friction factors and a few stopped particles.
struct State {
  std::vector<Real> x, y, vx, vy, fx, fy, dry, water, total, inverse, g_sin, g_cos, factor, lo_x,
      hi_x, lo_y, hi_y;
  explicit State(int n, std::uint64_t seed) {
    engine::Rng rng(seed);
    for (auto* a : {&x, &y, &vx, &vy, &fx, &fy, &dry, &water, &total, &inverse, &g_sin, &g_cos,
                    &factor, &lo_x, &hi_x, &lo_y, &hi_y})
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
      total[i] = dry[i] + water[i];
      inverse[i] = 1 / total[i];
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
            fy.data(),    total.data(), inverse.data(), g_sin.data(), g_cos.data(),
            factor.data(), lo_x.data(), hi_x.data(),   lo_y.data(),   hi_y.data()};
  }
};

// Eqs. 10-12 by hand for particle i of s: the velocity after a half kick of h.
std::pair<Real, Real> kicked(const State& s, int i, Real mu_d, Real h) {
  const Real m = s.dry[i] + s.water[i];
  const Real ux = s.vx[i] + (s.g_sin[i] + s.fx[i] / m) * h, uy = s.vy[i] + s.fy[i] / m * h;
  const Real speed = std::hypot(ux, uy), dv = mu_d * s.factor[i] * s.g_cos[i] * h;
  const Real keep = speed > dv ? 1 - dv / speed : 0;
  return {ux * keep, uy * keep};
}

}  // namespace

TEST_CASE("kick and drift: the pass over everyone equals the listed pass and Eqs. 10-13") {
  const int n = 103;  // not a multiple of the lane count: the scalar tail runs too
  std::vector<int> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  for (Real mu_d : {0.0, 0.4}) {
    State dense(n, 5), listed(n, 5);
    const State start(n, 5);
    const Real h = 0.3;
    std::vector<int> look_dense(n + 4), look_listed(n + 4);
    const int set_dense = engine::kick_and_drift(dense.arrays(), {nullptr, n}, mu_d, h / 2, h, 10,
                                                 5, false, look_dense.data());
    const int set_listed = engine::kick_and_drift(listed.arrays(), {ids.data(), n}, mu_d, h / 2,
                                                  h, 10, 5, false, look_listed.data());
    CAPTURE(mu_d);
    REQUIRE(set_dense == set_listed);
    int differing = 0, reversed = 0;
    std::vector<int> expected;
    for (int i = 0; i < n; ++i) {
      differing += dense.vx[i] != listed.vx[i] || dense.vy[i] != listed.vy[i] ||
                   dense.x[i] != listed.x[i] || dense.y[i] != listed.y[i];
      const auto [ux, uy] = kicked(start, i, mu_d, h / 2);
      CHECK(dense.vx[i] == Approx(ux).margin(1e-15));
      CHECK(dense.vy[i] == Approx(uy).margin(1e-15));
      reversed += ux * dense.vx[i] < 0 || uy * dense.vy[i] < 0;
      CHECK(dense.x[i] == start.x[i] + dense.vx[i] * h);  // Eq. 13 with the kicked velocity
      const Real x = dense.x[i], y = dense.y[i];
      const bool stays = x >= 0 && x < 10 && y >= 0 && y < 5 && x >= start.lo_x[i] &&
                         x < start.hi_x[i] && y >= start.lo_y[i] && y < start.hi_y[i];
      if (!stays) expected.push_back(i);
    }
    CHECK(differing == 0);
    CHECK(reversed == 0);
    REQUIRE(set_dense == static_cast<int>(expected.size()));
    CHECK(!expected.empty());
    CHECK(std::equal(expected.begin(), expected.end(), look_dense.begin()));
    CHECK(std::equal(expected.begin(), expected.end(), look_listed.begin()));
    CHECK(engine::kick_and_drift(dense.arrays(), {nullptr, n}, mu_d, 0, 0, 10, 5, true,
                                 look_dense.data()) == n);
  }
}

TEST_CASE("the summarising half kick equals the listed pass and a recount of the state") {
  const int n = 97;
  std::vector<int> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  for (Real mu_d : {0.0, 0.4}) {
    State dense(n, 9), listed(n, 9);
    const State start(n, 9);
    const Real h = 0.01, threshold2 = 0.09;
    const engine::KickSummary a =
        engine::half_kick_and_summarise(dense.arrays(), {nullptr, n}, mu_d, h, threshold2);
    const engine::KickSummary b =
        engine::half_kick_and_summarise(listed.arrays(), {ids.data(), n}, mu_d, h, threshold2);
    Real v2 = 0, a2 = 0, kinetic[4] = {0, 0, 0, 0}, speed[4] = {0, 0, 0, 0};
    Real serial_kinetic = 0;  // in plain id order: agrees to round-off
    int slow = 0, differing = 0;
    for (int i = 0; i < n; ++i) {  // brute force over the state after the kick
      differing += dense.vx[i] != listed.vx[i] || dense.vy[i] != listed.vy[i];
      const auto [ux, uy] = kicked(start, i, mu_d, h);
      CHECK(dense.vx[i] == Approx(ux).margin(1e-15));
      const Real m = dense.dry[i] + dense.water[i];
      // |F^(a) / M|^2, the force times the inverse mass, as the pass computes it.
      const Real ax = dense.g_sin[i] + dense.fx[i] * (1 / m), ay = dense.fy[i] * (1 / m);
      const Real speed2 = dense.vx[i] * dense.vx[i] + dense.vy[i] * dense.vy[i];
      v2 = std::max(v2, speed2);
      a2 = std::max(a2, ax * ax + ay * ay);
      kinetic[i % 4] += 0.5 * m * speed2;  // the k-th term into partial sum k mod 4
      serial_kinetic += 0.5 * m * speed2;
      speed[i % 4] += std::sqrt(speed2);
      slow += speed2 < threshold2;
    }
    const Real kinetic_sum = (kinetic[0] + kinetic[1]) + (kinetic[2] + kinetic[3]);
    const Real speed_sum = (speed[0] + speed[1]) + (speed[2] + speed[3]);
    CAPTURE(mu_d);
    CHECK(differing == 0);
    CHECK(slow > 0);
    for (const engine::KickSummary& s : {a, b}) {
      CHECK(s.bound.max_speed2 == v2);
      CHECK(s.bound.max_acceleration2 == a2);
      CHECK(s.kinetic_energy == kinetic_sum);  // same terms, same order
      CHECK(s.speed_sum == speed_sum);
      CHECK(s.kinetic_energy == Approx(serial_kinetic).epsilon(1e-14));
      CHECK(s.slow == slow);
    }
  }
  // The bound alone, as substep_limit takes it when no summary is at hand.
  State s(n, 3);
  const engine::MotionBound dense = engine::motion_bound(s.arrays(), {nullptr, n});
  const engine::MotionBound listed = engine::motion_bound(s.arrays(), {ids.data(), n});
  Real v2 = 0;
  for (int i = 0; i < n; ++i) v2 = std::max(v2, s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
  CHECK(dense.max_speed2 == v2);
  CHECK(listed.max_speed2 == v2);
  CHECK(dense.max_acceleration2 == listed.max_acceleration2);
}
