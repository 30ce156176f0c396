// A sliding block follows x(t) = x0 + g (sin a - mu_d cos a) t^2 / 2; friction that holds, holds.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/analytic.hpp"
#include "engine/simulation.hpp"
#include "engine_test_support.hpp"

using namespace rainslide;

TEST_CASE("a released block slides with the constant acceleration g (sin a - mu_d cos a)") {
  for (double slope : {30.0, 45.0, 60.0}) {
    const double mu_d = 0.3;
    engine::Params p = test::single_particle(slope, 0, 0.5, mu_d);  // tan 30 = 0.577 > 0.5
    engine::Simulation sim(p);
    const double x0 = sim.particles().x[0];
    sim.step();  // the quiet check of the first step triggers it
    REQUIRE(sim.particles().status[0] == engine::ParticleStatus::kMoving);
    const double t0 = sim.observables().dynamics_time;
    for (int k = 0; k < 400; ++k) {
      sim.step();
      const double t = sim.observables().dynamics_time - t0;
      const double expected = x0 + engine::sliding_distance(slope, p.gravity, mu_d, t);
      REQUIRE(sim.particles().x[0] == Approx(expected).epsilon(1e-9));
      REQUIRE(sim.particles().y[0] == Approx(p.grid_spacing / 2).epsilon(1e-12));
    }
    // Hand check at t = 4: x - x0 = 9.81 (sin a - 0.3 cos a) * 8.
    const double a = slope * std::acos(-1.0) / 180;
    CHECK(sim.particles().x[0] - x0 == Approx(9.81 * (std::sin(a) - 0.3 * std::cos(a)) * 8).epsilon(1e-9));
  }
}

TEST_CASE("with tan(alpha) < mu_s and no cohesion a particle never moves - whatever its mass") {
  for (double mass : {1e-6, 1e-4, 1.0, 1e3}) {
    engine::Params p = test::single_particle(30, 0, 0.6, 0.3);  // tan 30 = 0.577 < 0.6
    p.mass = mass;
    p.rain_intensity = 1;  // the mass keeps growing: friction grows with it
    p.rain_rate = 1;
    engine::Simulation sim(p);
    const double x0 = sim.particles().x[0];
    for (int k = 0; k < 500; ++k) sim.step();
    CAPTURE(mass);
    CHECK(sim.observables().triggered == 0);
    CHECK(sim.particles().x[0] == x0);
    CHECK(sim.particles().water[0] > 0);
  }
}

TEST_CASE("dynamic friction stops a block on a gentle slope and never reverses it") {
  // tan 10 deg = 0.176 < mu_d: a block launched downslope decelerates to rest.
  engine::Params p = test::single_particle(10, 0, 0.5, 0.4);
  engine::Particles start;
  start.resize(1);
  start.x[0] = 1;
  start.y[0] = 5;
  start.vx[0] = 2;
  start.dry_mass[0] = p.mass;
  start.status[0] = engine::ParticleStatus::kMoving;
  engine::Simulation sim(p, start);
  double previous_x = 1;
  for (int k = 0; k < 300; ++k) {
    sim.step();
    REQUIRE(sim.particles().vx[0] >= 0);
    REQUIRE(sim.particles().x[0] >= previous_x);
    previous_x = sim.particles().x[0];
  }
  CHECK(sim.particles().status[0] == engine::ParticleStatus::kResting);
  // Deceleration g (mu_d cos a - sin a): stopping distance v^2 / (2 d).
  const double a = 10 * std::acos(-1.0) / 180;
  const double decel = 9.81 * (0.4 * std::cos(a) - std::sin(a));
  CHECK(previous_x - 1 == Approx(4 / (2 * decel)).epsilon(1e-3));
}
