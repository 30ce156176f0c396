// What a viewer reads: the step's viewer between sub-steps changes no bit, local_state() gives
// each accessor's value, and the slope state summed in blocks on threads matches a plain loop
// over the accessors and does not depend on the threads.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/simulation.hpp"
#include "engine_test_support.hpp"

using namespace rainslide;
using test::same_bits;

namespace {

// The default reading on a slope too steep to hold: 70 x 70 = 4900 particles (two blocks of
// the slope state's sums), an avalanche from the first steps, with a runout zone.
engine::Simulation steep_slope(int threads) {
  engine::Params p = engine::preset("sim1");
  p.grid_nx = p.grid_ny = 70;
  p.slope_length = 140;
  p.slope_width = 70;
  p.toe = 84;
  p.slope_angle = 40;
  p.cohesion = 0;
  p.threads = threads;
  return engine::Simulation(p);
}

}  // namespace

TEST_CASE("a viewer between sub-steps sees each sub-step and changes no bit", "[engine][viewer]") {
  engine::Simulation viewed = steep_slope(2);
  for (int s = 0; s < 5; ++s) viewed.step();
  engine::Simulation plain = viewed;
  int calls = 0, substeps = 0, differing = 0;
  for (int s = 0; s < 20; ++s) {
    const engine::RealArray before = viewed.particles().x;
    // Asked for after every other step, as a run's writer does: the viewer then sees that
    // step's; otherwise one of its own sub-step.
    const bool asked = s % 2 == 0;
    const engine::SlopeState last = asked ? viewed.slope_state() : engine::SlopeState{};
    int calls_in_step = 0;
    viewed.step([&](const engine::Simulation& sim) {
      ++calls_in_step;
      // What a view reads: the slope state (a cache), every particle's local state.
      const engine::SlopeState& now = sim.slope_state();
      CHECK(now.min_factor_of_safety > 0);
      if (asked) CHECK(same_bits(now.mean_factor_of_safety, last.mean_factor_of_safety));
      sim.parallel_for(sim.particles().size(), [&](int from, int to) {
        for (int i = from; i < to; ++i) (void)sim.local_state(i);
      });
      if (!same_bits(sim.particles().x, before)) ++differing;
    });
    plain.step();
    const int n = viewed.observables().substeps;
    // After each sub-step but the step's last (the step's end is not the viewer's).
    CHECK(calls_in_step == std::max(0, n - 1));
    calls += calls_in_step;
    substeps += n;
  }
  REQUIRE(substeps > 40);  // the case is about steps of several sub-steps
  CHECK(differing == calls);  // each call saw positions the step had moved
  for (auto member : {&engine::Particles::x, &engine::Particles::y, &engine::Particles::vx,
                      &engine::Particles::vy, &engine::Particles::fx, &engine::Particles::fy,
                      &engine::Particles::water})
    CHECK(same_bits(viewed.particles().*member, plain.particles().*member));
  CHECK(same_bits(viewed.observables().kinetic_energy, plain.observables().kinetic_energy));
  // The slope state after the step is the step's, not a sub-step's the viewer asked for.
  CHECK(same_bits(viewed.slope_state().mean_factor_of_safety,
                  plain.slope_state().mean_factor_of_safety));
  CHECK(viewed.slope_state().below_one == plain.slope_state().below_one);
}

TEST_CASE("local_state gives each accessor's value", "[engine][viewer]") {
  engine::Simulation sim = steep_slope(1);
  for (int s = 0; s < 30; ++s) sim.step();
  REQUIRE(sim.observables().moving > 0);
  int checked_moving = 0;
  for (int i = 0; i < sim.particles().size(); ++i) {
    const engine::Simulation::LocalState l = sim.local_state(i);
    CHECK(same_bits(l.saturation, sim.saturation_at(i)));
    if (sim.particles().status[i] == engine::ParticleStatus::kLeft) {
      CHECK(std::isnan(l.factor_of_safety));
      continue;
    }
    checked_moving += sim.particles().status[i] == engine::ParticleStatus::kMoving;
    CHECK(same_bits(l.factor_of_safety, sim.factor_of_safety(i)));
    CHECK(same_bits(l.infinite_slope_factor_of_safety, sim.infinite_slope_factor_of_safety(i)));
    CHECK(same_bits(l.static_friction, sim.static_friction_at(i)));
    CHECK(same_bits(l.cohesion, sim.cohesion_at(i)));
    const engine::Simulation::ForceBalance b = sim.force_balance(i);
    CHECK(same_bits(l.balance.driving, b.driving));
    CHECK(same_bits(l.balance.resisting, b.resisting));
    CHECK(same_bits(l.balance.factor_of_safety, b.factor_of_safety));
    CHECK(l.held == sim.held_by_wall(i));
  }
  CHECK(checked_moving > 0);
}

TEST_CASE("the slope state in blocks on threads is a plain loop's, on any number of threads",
          "[engine][viewer]") {
  engine::Simulation one = steep_slope(1);
  engine::Simulation two = steep_slope(2);
  for (int s = 0; s < 40; ++s) {
    one.step();
    two.step();
  }
  const engine::SlopeState& a = one.slope_state();
  const engine::SlopeState& b = two.slope_state();
  CHECK(same_bits(a.mean_static_friction, b.mean_static_friction));
  CHECK(same_bits(a.mean_saturation, b.mean_saturation));
  CHECK(same_bits(a.mean_factor_of_safety, b.mean_factor_of_safety));
  CHECK(same_bits(a.min_factor_of_safety, b.min_factor_of_safety));
  CHECK(a.weakest_particle == b.weakest_particle);
  CHECK(a.below_one == b.below_one);
  // Against a plain loop over the accessors.
  double friction = 0, saturation = 0, pressure = 0, fs_sum = 0, max_pressure = 0;
  double fs_min = std::numeric_limits<double>::infinity();
  int on_slope = 0, sloped = 0, below = 0, weakest = -1;
  const engine::Particles& p = one.particles();
  for (int i = 0; i < p.size(); ++i) {
    if (p.status[i] == engine::ParticleStatus::kLeft) continue;
    ++on_slope;
    friction += one.static_friction_at(i);
    saturation += one.saturation_at(i);
    pressure += p.pore_pressure_ratio[i];
    max_pressure = std::max(max_pressure, p.pore_pressure_ratio[i]);
    const double fs = one.infinite_slope_factor_of_safety(i);
    if (!std::isfinite(fs)) continue;  // the flat runout: nothing drives
    ++sloped;
    fs_sum += fs;
    below += fs < 1;
    if (fs < fs_min) {
      fs_min = fs;
      weakest = i;
    }
  }
  REQUIRE(on_slope > 4096);  // more than one block
  REQUIRE(sloped < on_slope);  // some stand on the runout
  CHECK(a.mean_static_friction == Approx(friction / on_slope).epsilon(1e-12));
  CHECK(a.mean_saturation == Approx(saturation / on_slope).epsilon(1e-12));
  CHECK(a.mean_pore_pressure_ratio == Approx(pressure / on_slope).epsilon(1e-12));
  CHECK(a.max_pore_pressure_ratio == max_pressure);
  CHECK(a.mean_factor_of_safety == Approx(fs_sum / sloped).epsilon(1e-12));
  CHECK(a.min_factor_of_safety == fs_min);
  CHECK(a.weakest_particle == weakest);
  CHECK(a.below_one == below);
}

namespace {

// The slope state as a new pass over every block gives it: a copy told its rain again (a
// command, which marks every block) sums them all.
engine::SlopeState summed_anew(const engine::Simulation& sim) {
  engine::Simulation copy = sim;
  copy.apply(engine::SetRainIntensity{sim.params().rain_intensity});
  return copy.slope_state();
}

bool same_state(const engine::SlopeState& a, const engine::SlopeState& b) {
  return same_bits(a.mean_static_friction, b.mean_static_friction) &&
         same_bits(a.mean_dynamic_friction, b.mean_dynamic_friction) &&
         same_bits(a.mean_saturation, b.mean_saturation) &&
         same_bits(a.mean_pore_pressure_ratio, b.mean_pore_pressure_ratio) &&
         same_bits(a.max_pore_pressure_ratio, b.max_pore_pressure_ratio) &&
         same_bits(a.min_factor_of_safety, b.min_factor_of_safety) &&
         same_bits(a.mean_factor_of_safety, b.mean_factor_of_safety) &&
         a.weakest_particle == b.weakest_particle && a.below_one == b.below_one;
}

}  // namespace

TEST_CASE("the slope state kept per block is a new pass's, bit for bit", "[engine][viewer]") {
  // 200 x 50 = 10 000 particles, three blocks of 4096 ids (ids run across the slope first, so
  // a block is a band of about 82 columns); a slippery band across the two lower blocks slides
  // over the toe and off the slope's end, while rain falls between the avalanche's steps.
  engine::Params p = engine::preset("sim1");
  p.grid_nx = 200;
  p.grid_ny = 50;
  p.slope_length = 203;
  p.slope_width = 50;
  p.toe = 200;
  p.threads = 2;
  engine::Simulation sim(p);
  for (int s = 0; s < 20; ++s) sim.step();
  // The ground of x in [150, 170) made slippery (friction factor 0.05): that band slides, the
  // grains below it hold until pushed, and for many steps some blocks have no mover.
  engine::Surface ground = sim.surface();
  for (int cx = 0; cx < ground.nx(); ++cx)
    if ((cx + 0.5) * ground.cell >= 150 && (cx + 0.5) * ground.cell < 170)
      ground.friction_factor.row(cx).setConstant(0.05);
  sim.apply(engine::PaintSurface{engine::SurfaceField::kFrictionFactor, ground.friction_factor});
  int checked = 0, partial = 0, rain = 0;
  for (int s = 0; s < 400; ++s) {
    const double rain_time = sim.observables().rain_time;
    sim.step();
    rain += sim.observables().rain_time > rain_time;
    // Read every step, as the timeseries writer does, or every third step.
    if (sim.observables().moving > 0 && s % 3 != 0) continue;
    bool in_block[3] = {false, false, false};
    for (int i = 0; i < sim.particles().size(); ++i)
      if (sim.particles().status[i] != engine::ParticleStatus::kResting) in_block[i / 4096] = true;
    partial += !(in_block[0] && in_block[1] && in_block[2]) && sim.observables().moving > 0;
    CHECK(same_state(sim.slope_state(), summed_anew(sim)));
    ++checked;
  }
  double furthest = 0;
  for (int i = 0; i < sim.particles().size(); ++i) furthest = std::max(furthest, sim.particles().x[i]);
  INFO("checked " << checked << ", with movers in some blocks only " << partial << ", rain "
                  << rain << ", furthest " << furthest << ", left " << sim.observables().left);
  CHECK(partial > 20);
  CHECK(rain > 20);
  CHECK(furthest > p.toe);          // some crossed the toe (a new surface look-up)
  CHECK(sim.observables().left > 0);  // and some left the slope
}
