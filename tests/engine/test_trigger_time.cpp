// Eq. 18: an isolated particle of constant mass triggers at the analytic time.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/analytic.hpp"
#include "engine/simulation.hpp"
#include "engine_test_support.hpp"

using namespace rainslide;

namespace {

// Rain clock at the first trigger, or -1 if none by `until`.
double simulated_trigger_time(const engine::Params& p, double until) {
  engine::Simulation sim(p);
  while (sim.observables().rain_time < until) {
    sim.step();
    if (!sim.triggers().empty()) return sim.triggers().front().rain_time;
  }
  return -1;
}

engine::Params lubricated(double slope, double cohesion, double mass) {
  engine::Params p = test::single_particle(slope, cohesion, 1.15, 0.3);
  p.static_friction_wet = 0.45;
  p.dynamic_friction_wet = 0.2;
  p.lubrication_rate = 0.5;
  p.mass = mass;
  p.gravity = 9.81;
  return p;
}

}  // namespace

TEST_CASE("Eq. 18 trigger time is met within one step over slopes and cohesions") {
  for (double slope : {30.0, 35.0, 40.0, 45.0, 48.0}) {
    for (double cohesion : {0.0, 0.001, 0.01}) {
      const engine::Params p = lubricated(slope, cohesion, 0.01);
      const double expected = engine::trigger_time(slope, p.mass, p.gravity, cohesion,
                                                   p.static_friction_dry, p.static_friction_wet,
                                                   p.lubrication_rate);
      CAPTURE(slope, cohesion, expected);
      if (!std::isfinite(expected)) continue;  // covered by the never-triggers case
      REQUIRE(expected > 0);
      const double simulated = simulated_trigger_time(p, expected + 1);
      // Checked at the end of each step: the first step end at or after T.
      CHECK(simulated >= expected - 1e-9);
      CHECK(simulated < expected + p.dt + 1e-9);
    }
  }
}

TEST_CASE("Eq. 18 by hand: tan 40 deg - no cohesion") {
  // T = -(1/w0) ln((tan a - mu_inf) / (mu_0 - mu_inf)) with tan 40 = 0.8390996
  const double by_hand = -std::log((0.83909963 - 0.45) / (1.15 - 0.45)) / 0.5;
  CHECK(engine::trigger_time(40, 0.01, 9.81, 0, 1.15, 0.45, 0.5) == Approx(by_hand).epsilon(1e-7));
}

TEST_CASE("never triggers when even the wet friction holds - triggers at once when the dry one fails") {
  SECTION("tan(alpha) below mu_inf") {
    const engine::Params p = lubricated(20, 0, 0.01);  // tan 20 = 0.36 < 0.45
    CHECK(std::isinf(engine::trigger_time(20, 0.01, 9.81, 0, 1.15, 0.45, 0.5)));
    CHECK(simulated_trigger_time(p, 50) < 0);
  }
  SECTION("cohesion larger than the whole weight") {
    // Fig. 3b's printed values: c' = 0.1 > m g = 0.0981, so Eq. 18 has no solution.
    CHECK(std::isinf(engine::trigger_time(60, 0.01, 9.81, 0.1, 1.15, 0.45, 0.5)));
    CHECK(simulated_trigger_time(lubricated(60, 0.1, 0.01), 50) < 0);
  }
  SECTION("tan(alpha) above mu_0") {
    const engine::Params p = lubricated(50, 0, 0.01);  // tan 50 = 1.19 > 1.15
    CHECK(engine::trigger_time(50, 0.01, 9.81, 0, 1.15, 0.45, 0.5) == 0);
    CHECK(simulated_trigger_time(p, 1) == Approx(p.dt));  // the first step's check
  }
}
