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

TEST_CASE("beyond the toe the ground is flat: a slider stops at v_toe^2 / (2 mu_d g)") {
  engine::Params p = test::single_particle(30, 0, 0.5, 0.3);  // tan 30 > mu_s: released at once
  p.toe = 20;
  p.slope_length = 200;
  engine::Simulation sim(p);
  const double x0 = sim.particles().x[0];
  for (int k = 0; k < 3000 && sim.observables().moving + (k == 0) > 0; ++k) sim.step();
  REQUIRE(sim.particles().status[0] == engine::ParticleStatus::kResting);
  const double a = 30 * std::acos(-1.0) / 180;
  const double v_toe2 = 2 * 9.81 * (std::sin(a) - 0.3 * std::cos(a)) * (p.toe - x0);
  const double expected = p.toe + v_toe2 / (2 * 0.3 * 9.81);
  // The toe is crossed between sub-steps of at most 0.05 sigma: allow a few of them.
  CHECK(sim.particles().x[0] == Approx(expected).margin(0.2));
  CHECK(sim.observables().left == 0);
}

TEST_CASE("lateral edges: open lets a particle leave - a wall reflects it - periodic wraps it") {
  for (auto lateral : {engine::LateralBoundary::kOpen, engine::LateralBoundary::kWall,
                       engine::LateralBoundary::kPeriodic}) {
    engine::Params p = test::single_particle(0, 0, 0, 0);  // flat and frictionless: v constant
    p.lateral = lateral;
    p.velocity_threshold = 0;
    engine::Particles start;
    start.resize(1);
    start.x[0] = 5;
    start.y[0] = 9;
    start.vy[0] = 1;  // across the slope, towards y = width = 10
    start.dry_mass[0] = p.mass;
    start.status[0] = engine::ParticleStatus::kMoving;
    engine::Simulation sim(p, start);
    for (int k = 0; k < 150; ++k) sim.step();  // t = 1.5: it reaches y = 10 at t = 1
    CAPTURE(static_cast<int>(lateral));
    switch (lateral) {
      case engine::LateralBoundary::kOpen:
        CHECK(sim.observables().left == 1);
        break;
      case engine::LateralBoundary::kWall:
        CHECK(sim.particles().y[0] == Approx(10 - 0.5).margin(1e-9));
        CHECK(sim.particles().vy[0] == -1);
        break;
      case engine::LateralBoundary::kPeriodic:
        CHECK(sim.particles().y[0] == Approx(0.5).margin(1e-9));
        CHECK(sim.particles().vy[0] == 1);
        break;
    }
  }
}
