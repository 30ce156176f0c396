// Rain intake (Eq. 5): mean and variance of one step's intake; conservation of particle count.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "engine/simulation.hpp"
#include "engine_test_support.hpp"

using namespace rainslide;

namespace {

engine::Params quiet_slope(int n) {
  engine::Params p = test::paper();
  p.grid_nx = p.grid_ny = n;
  p.slope_length = p.slope_width = n;
  p.cohesion = 1e9;  // nothing moves: only the rain acts
  p.hydrology = engine::Hydrology::kUnbounded;  // Eq. 5 as printed: no capacity, no drainage
  p.friction_driver = engine::FrictionDriver::kWetting;
  return p;
}

// Sample mean and variance of one step's intake per particle.
std::pair<double, double> one_step_intake(const engine::Params& p) {
  engine::Simulation sim(p);
  sim.step();
  const auto& water = sim.particles().water;
  const double mean = water.mean();
  const double variance = (water - mean).square().sum() / static_cast<double>(water.size() - 1);
  return {mean, variance};
}

}  // namespace

TEST_CASE("multiplicative rain: dM = M I u dt - u uniform in (0 - rain_rate)") {
  engine::Params p = quiet_slope(100);  // 10^4 particles
  p.rain_intensity = 2;
  const double scale = p.mass * p.rain_intensity * p.rain_rate * p.dt;  // dM = scale * U[0,1)
  const auto [mean, variance] = one_step_intake(p);
  const double n = 1e4;
  const double expected_mean = scale / 2, expected_variance = scale * scale / 12;
  CHECK(std::abs(mean - expected_mean) < 4 * std::sqrt(expected_variance / n));
  // Var of the sample variance of U[0,1) is (1/80 - 1/144) / n.
  CHECK(std::abs(variance - expected_variance) <
        4 * scale * scale * std::sqrt((1.0 / 80 - 1.0 / 144) / n));
}

TEST_CASE("additive rain: dw = m I u dt - u uniform in (0 - rain_rate), the multiplicative footing") {
  engine::Params p = quiet_slope(100);
  p.rain_mode = engine::RainMode::kAdditive;
  p.rain_intensity = 0.5;
  const double scale = p.mass * p.rain_intensity * p.rain_rate * p.dt;
  const auto [mean, variance] = one_step_intake(p);
  CHECK(std::abs(mean - scale / 2) < 4 * std::sqrt(scale * scale / 12 / 1e4));
  CHECK(variance == Approx(scale * scale / 12).epsilon(0.05));
}

TEST_CASE("multiplicative rain compounds: mean mass after k steps is m (1 + I r dt / 2)^k") {
  engine::Params p = quiet_slope(60);
  p.rain_rate = 1;  // large, to see compounding in few steps
  engine::Simulation sim(p);
  const int k = 200;
  for (int s = 0; s < k; ++s) sim.step();
  const double expected = p.mass * std::pow(1 + p.rain_rate * p.dt / 2, k);
  const double mean_mass = p.mass + sim.particles().water.mean();
  CHECK(mean_mass == Approx(expected).epsilon(0.002));
}

TEST_CASE("no rain - no water - intensity changes take effect at the next step") {
  engine::Params p = quiet_slope(10);
  p.rain_intensity = 0;
  engine::Simulation sim(p);
  for (int s = 0; s < 10; ++s) sim.step();
  CHECK(sim.observables().total_water == 0);
  sim.apply(engine::SetRainIntensity{1});
  sim.step();
  CHECK(sim.observables().total_water > 0);
  CHECK(sim.observables().rain_intensity == 1);
}

TEST_CASE("particles on the slope plus those that left always make N") {
  engine::Simulation sim(test::active_slope(16, 40));
  const int n = sim.particles().size();
  int left = 0;
  for (int s = 0; s < 4000; ++s) {
    sim.step();
    const auto& o = sim.observables();
    REQUIRE(o.on_slope + o.left == n);
    int counted = 0;
    for (int i = 0; i < n; ++i) counted += sim.particles().status[i] == engine::ParticleStatus::kLeft;
    REQUIRE(counted == o.left);
    left = o.left;
  }
  CHECK(left > 0);  // the test saw particles leave
}

TEST_CASE("time-scale separation: the rain clock stands still while anything slides") {
  engine::Params p = test::active_slope(10, 30);
  for (bool separation : {true, false}) {
    p.time_scale_separation = separation;
    engine::Simulation sim(p);
    int sliding_steps = 0;
    for (int s = 0; s < 3000; ++s) {
      const double rain_before = sim.observables().rain_time;
      const double water_before = sim.observables().total_water;
      const bool was_moving = sim.observables().moving > 0;
      sim.step();
      CHECK(sim.observables().dynamics_time == Approx((s + 1) * p.dt));
      if (!was_moving) continue;
      ++sliding_steps;
      if (separation) {
        REQUIRE(sim.observables().rain_time == rain_before);
        REQUIRE(sim.observables().total_water <= water_before);  // only loss by leaving
      } else {
        REQUIRE(sim.observables().rain_time == Approx(rain_before + p.dt));
      }
    }
    CHECK(sliding_steps > 0);
  }
}

TEST_CASE("water that compounds past a double is a numerical failure at that step, never an inf") {
  engine::Params p = quiet_slope(4);
  p.slope_angle = 0;        // however heavy the particles grow, nothing drives them downslope
  p.rain_intensity = 1000;  // the largest intake validate() allows: a step at most doubles M
  p.rain_rate = 0.1;
  REQUIRE(p.rain_intensity * p.rain_rate * p.dt == Approx(engine::kModelBounds.max_intake_per_step));
  engine::Simulation sim(p);
  double last_total = 0;
  bool failed = false;
  for (int s = 0; s < 5000 && !failed; ++s) {
    try {
      sim.step();
      last_total = sim.observables().total_water;
      REQUIRE(std::isfinite(last_total));
    } catch (const engine::NumericalError& e) {
      failed = true;
      CHECK_THAT(e.what(), Catch::Matchers::Contains("overflowed") &&
                               Catch::Matchers::Contains("rain_intensity 1000"));
    }
  }
  REQUIRE(failed);
  // With at most a doubling per step, the sum overflows only after it passed DBL_MAX / 2.
  CHECK(last_total > std::numeric_limits<double>::max() / 4);
  CHECK_THROWS_AS(sim.step(), engine::NumericalError);  // and the simulation stays failed
}
