// Interventions against statics: a toe cut takes the support of the blocks above (and an
// avalanche follows on a slope set near failure), a drain raises the factor of safety and keeps
// the water low, roots add cohesion, a load adds weight, a wall stops blocks and carries what
// friction cannot; each undone; assets record the avalanches that reach them.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/simulation.hpp"

using namespace rainslide;
using engine::InterventionKind;
using engine::Real;

namespace {

const Real kAlpha = 22 * std::acos(-1.0) / 180;

// A dry slope of 22 degrees without disorder or rain: effective stress with r_u = 0, so mu_s is
// static_friction_dry x the painted factor.
engine::Params dry_slope(int nx, int ny, Real spacing) {
  engine::Params p = engine::preset("sim1");
  p.grid_nx = nx;
  p.grid_ny = ny;
  p.grid_spacing = spacing;
  p.slope_length = 40;
  p.slope_width = ny * spacing;
  p.toe = -1;
  p.cohesion = p.cohesion_noise = 0;
  p.friction_spread = 0;
  p.rain_intensity = 0;
  p.slope_angle = 22;
  return p;
}

// Static and dynamic friction as given, wet or dry (no Eq. 9 here).
void friction(engine::Params& p, Real mu_s, Real mu_d) {
  p.static_friction_dry = p.static_friction_wet = mu_s;
  p.dynamic_friction_dry = p.dynamic_friction_wet = mu_d;
}

engine::Intervene intervention(InterventionKind kind, Real x, Real y, Real w, Real h,
                               Real amount = 0) {
  return {kind, {x, y, w, h}, amount};
}

int count_status(const engine::Simulation& sim, engine::ParticleStatus s) {
  return static_cast<int>((sim.particles().status == s).count());
}

}  // namespace

TEST_CASE("a toe cut takes the support of the block above it, and the slope set near failure slides") {
  // A column of 6 blocks at 0.95 x 2r: each contact pushes with f. The toe block (x = 5.225)
  // stands on a strong buttress (and the top one, pushed upslope, on rock); the others on mu_s = 0.6, which holds a block's own weight
  // (tan 22 = 0.40) but not its weight and a push f. Inside the column the pushes cancel; the
  // toe block carries the last one.
  engine::Params p = dry_slope(6, 1, 0.95);
  p.slope_width = 3;
  engine::Simulation sim(p);
  Eigen::ArrayXXd factor = sim.surface().friction_factor;
  factor.setConstant(0.6 / p.static_friction_dry);
  const int toe_cell = sim.surface().cell_x(sim.particles().x[5]);
  factor.row(toe_cell).setConstant(1000);
  factor.row(0).setConstant(1000);  // the top block, pushed upslope, on rock too
  sim.apply(engine::PaintSurface{engine::SurfaceField::kFrictionFactor, factor});
  sim.step();
  REQUIRE(sim.events().empty());  // it holds
  REQUIRE(sim.surface().cell_x(sim.particles().x[4]) != toe_cell);
  const Real weight = p.mass * p.gravity;
  const Real f = sim.pair_potential().force_over_r(0.95 * 0.95) * 0.95;
  REQUIRE(f > weight * (0.6 * std::cos(kAlpha) - std::sin(kAlpha)));  // near failure
  const Real before = sim.factor_of_safety(4);
  CHECK(before == Approx(0.6 / std::tan(kAlpha)).epsilon(1e-6));  // its push cancels
  // The cut: the toe block goes.
  sim.apply(intervention(InterventionKind::kCut, 5.0, 0, 1.0, 3));
  CHECK(sim.particles().status[5] == engine::ParticleStatus::kLeft);
  CHECK(sim.interventions().removed == 1);
  const Real after = sim.factor_of_safety(4);
  CAPTURE(before, after, f / weight);
  CHECK(after == Approx(0.6 * weight * std::cos(kAlpha) / (weight * std::sin(kAlpha) + f))
                     .epsilon(1e-6));
  CHECK(after < 1);
  sim.step();
  REQUIRE(sim.events().size() == 1);
  CHECK(sim.triggers().front().particle == 4);  // the block that lost its support goes first
  for (int step = 0; step < 3000 && sim.observables().moving > 0; ++step) sim.step();
  CHECK(sim.events().front().particles >= 1);
  // Blocks on the slope plus those that left (the cut one among them) make N.
  CHECK(sim.observables().on_slope + sim.observables().left == 6);
  CHECK(sim.observables().removed == 1);
  CHECK(sim.events().front().left == count_status(sim, engine::ParticleStatus::kLeft) - 1);
}

TEST_CASE("undoing a cut puts the soil back where it was, at rest") {
  engine::Params p = dry_slope(4, 4, 1.0);
  friction(p, 2, 1);  // nothing slides
  engine::Simulation sim(p);
  const engine::Particles start = sim.particles();
  sim.apply(intervention(InterventionKind::kCut, 0, 0, 2, 2));
  CHECK(sim.interventions().removed == 4);
  sim.step();
  CHECK(sim.observables().on_slope == 12);
  sim.apply(engine::UndoIntervention{});
  sim.step();
  CHECK(sim.observables().on_slope == 16);
  CHECK(sim.observables().removed == 0);
  CHECK((sim.particles().x == start.x).all());
  CHECK((sim.particles().status == engine::ParticleStatus::kResting).all());
  CHECK_THROWS_WITH(sim.apply(engine::UndoIntervention{}),
                    Catch::Contains("no intervention"));
}

TEST_CASE("a drain holds the water and the pore pressure down and raises the factor of safety") {
  engine::Params p = dry_slope(6, 4, 1.0);
  friction(p, 1.2, 0.6);  // it holds even saturated
  p.cohesion = 0.002;
  p.rain_intensity = 5;
  p.rain_rate = 0.05;
  p.infiltration_lag = 1;
  p.initial_saturation = 0.9;
  engine::Simulation wet(p), drained(p);
  const engine::Region region{0, 0, 3, 4};  // the upper half
  drained.apply(intervention(InterventionKind::kDrain, region.x, region.y, region.w, region.h,
                             0.2));
  for (int step = 0; step < 300; ++step) {
    wet.step();
    drained.step();
  }
  REQUIRE(wet.events().empty());
  int inside = 0;
  for (int i = 0; i < 24; ++i) {
    const Real x = drained.particles().x[i], y = drained.particles().y[i];
    if (region.contains(x, y)) {
      ++inside;
      CHECK(drained.saturation_at(i) <= 0.2 * (1 + 1e-12));
      CHECK(drained.particles().pore_pressure_ratio[i] <=
            0.2 * p.saturated_pore_pressure_ratio * (1 + 1e-12));
      CHECK(wet.saturation_at(i) > 0.9);
      CHECK(drained.infinite_slope_factor_of_safety(i) > wet.infinite_slope_factor_of_safety(i));
    } else {  // untouched outside: the same bits
      CHECK(drained.particles().water[i] == wet.particles().water[i]);
      CHECK(drained.particles().pore_pressure_ratio[i] == wet.particles().pore_pressure_ratio[i]);
    }
  }
  CHECK(inside == 12);
  CHECK(drained.interventions().drained_water > 0);
  CHECK(drained.observables().total_water < wet.observables().total_water);
  // Undone, the drained cells fill again.
  drained.apply(engine::UndoIntervention{});
  for (int step = 0; step < 300; ++step) drained.step();
  CHECK(drained.saturation_at(0) > 0.2);
}

TEST_CASE("roots add cohesion, a load adds weight: the factor of safety moves as statics says") {
  engine::Params p = dry_slope(4, 4, 1.0);
  friction(p, 0.5, 0.3);
  p.cohesion = 0.05;
  engine::Simulation sim(p);
  const Real weight = p.mass * p.gravity;
  const Real mu = 0.5;
  const auto infinite_slope = [&](Real c, Real w) {
    return (c + mu * w * std::cos(kAlpha)) / (w * std::sin(kAlpha));
  };
  CHECK(sim.infinite_slope_factor_of_safety(0) == Approx(infinite_slope(0.05, weight)));
  const Eigen::ArrayXXd cohesion = sim.surface().cohesion;
  sim.apply(intervention(InterventionKind::kRoots, 0, 0, 2, 4, 0.03));
  CHECK(sim.cohesion_at(0) == Approx(0.08));
  CHECK(sim.cohesion_at(15) == Approx(0.05));  // x = 3.5: outside
  CHECK(sim.infinite_slope_factor_of_safety(0) == Approx(infinite_slope(0.08, weight)));
  sim.apply(intervention(InterventionKind::kLoad, 0, 0, 4, 2, 2 * p.mass));  // y < 2
  CHECK(sim.particles().dry_mass[0] == Approx(3 * p.mass));
  CHECK(sim.particles().dry_mass[3] == p.mass);  // y = 3.5
  CHECK(sim.infinite_slope_factor_of_safety(0) == Approx(infinite_slope(0.08, 3 * weight)));
  CHECK(sim.infinite_slope_factor_of_safety(12) == Approx(infinite_slope(0.05, 3 * weight)));
  sim.step();
  sim.apply(engine::UndoIntervention{});  // the load
  CHECK(sim.particles().dry_mass[0] == p.mass);
  sim.apply(engine::UndoIntervention{});  // the roots
  CHECK((sim.surface().cohesion == cohesion).all());
  CHECK(sim.interventions().applied.empty());
  CHECK_THROWS_WITH(sim.apply(intervention(InterventionKind::kRoots, 0, 0, 0, 4, 1)),
                    Catch::Contains("w > 0"));
  CHECK_THROWS_WITH(sim.apply(intervention(InterventionKind::kDrain, 0, 0, 1, 4, 2)),
                    Catch::Contains("[0, 1]"));
}

TEST_CASE("a wall stops sliding blocks and carries their weight's pull less friction") {
  // Three blocks across the slope, 2 apart (beyond the cutoff: no contacts), on mu_s = 0.3 <
  // tan 22: they slide until the wall at x = 6 holds them. At rest each one's weight pulls
  // W sin a downslope, friction holds mu_s W cos a of it, the wall the rest.
  engine::Params p = dry_slope(1, 3, 2.0);
  friction(p, 0.3, 0.25);
  engine::Simulation sim(p);
  sim.apply(intervention(InterventionKind::kWall, 6, 0, 0, 6));
  sim.step();
  REQUIRE(sim.events().size() == 1);
  for (int step = 0; step < 20000 && sim.observables().moving > 0; ++step) sim.step();
  REQUIRE(sim.observables().moving == 0);
  CHECK_FALSE(sim.events().front().ongoing());
  const Real weight = p.mass * p.gravity;
  for (int i = 0; i < 3; ++i) {
    CHECK(sim.particles().x[i] < 6);
    CHECK(sim.particles().x[i] > 6 - p.radius);
    CHECK(sim.held_by_wall(i));
  }
  const Real expected = 3 * weight * (std::sin(kAlpha) - 0.3 * std::cos(kAlpha));
  CHECK(sim.wall_force() == Approx(expected).epsilon(1e-9));
  CHECK(sim.interventions().wall_impulse > 0);
  // Without the wall they slide on.
  sim.apply(engine::UndoIntervention{});
  sim.step();
  CHECK(sim.observables().moving == 3);
  CHECK(sim.wall_force() == 0);
}

TEST_CASE("an asset records the avalanche that reaches it, with the energy it arrives with") {
  // One block slides from x = 0.5 down 22 degrees on mu_d = 0.2 into a house at x in [10, 12):
  // it arrives with (1/2) m v^2 = m a d, a = g (sin a - mu_d cos a), d = 9.5.
  engine::Params p = dry_slope(1, 1, 1.0);
  p.slope_width = 3;
  friction(p, 0.3, 0.2);
  engine::Simulation sim(p);
  sim.apply(engine::PlaceAsset{"house", {10, 0, 2, 3}});
  sim.apply(engine::PlaceAsset{"barn", {20, 2, 2, 1}});  // off its path
  for (int step = 0; step < 2000 && sim.particles().x[0] < 13; ++step) sim.step();
  REQUIRE(sim.hits().size() == 1);
  const engine::HitRecord& hit = sim.hits().front();
  CHECK(hit.asset == 0);
  CHECK(hit.event == 0);
  CHECK(hit.particles == 1);
  const Real a = p.gravity * (std::sin(kAlpha) - 0.2 * std::cos(kAlpha));
  CHECK(hit.kinetic_energy == Approx(p.mass * a * 9.5).epsilon(0.02));
  CHECK_THROWS_WITH(sim.apply(engine::PlaceAsset{"", {0, 0, 1, 1}}), Catch::Contains("name"));
}

TEST_CASE("the same interventions at the same steps give the same bits") {
  engine::Params p = dry_slope(8, 6, 0.95);
  friction(p, 0.55, 0.35);
  p.rain_intensity = 1;
  p.cohesion_noise = 0.001;
  p.friction_spread = 0.3;
  const auto run = [&] {
    engine::Simulation sim(p);
    for (int step = 0; step < 400; ++step) {
      if (step == 10) sim.apply(intervention(InterventionKind::kCut, 6.5, 0, 2, 6));
      if (step == 20) sim.apply(intervention(InterventionKind::kWall, 20, 0, 0, 6));
      if (step == 30) sim.apply(intervention(InterventionKind::kDrain, 0, 0, 3, 6, 0.1));
      sim.step();
    }
    return sim;
  };
  const engine::Simulation a = run(), b = run();
  CHECK((a.particles().x == b.particles().x).all());
  CHECK((a.particles().water == b.particles().water).all());
  CHECK(a.events().size() == b.events().size());
  CHECK(a.events().size() >= 1);
}
