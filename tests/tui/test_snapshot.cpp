// The snapshot copies the simulation's public state; checked against the initial grid and Eq. 2.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/simulation.hpp"
#include "tui/snapshot.hpp"

using namespace rainslide;

namespace {
engine::Params small_params() {
  engine::Params p;
  p.grid_nx = 4;
  p.grid_ny = 3;
  p.slope_length = 10;
  p.slope_width = 5;
  p.seed = 7;
  return p;
}
}  // namespace

TEST_CASE("snapshot of a fresh grid", "[snapshot]") {
  const engine::Params p = small_params();
  const engine::Simulation sim(p);
  tui::RunInfo info;
  info.scenario = "tiny";
  info.seed = 7;
  const tui::Snapshot s = tui::make_snapshot(sim, info);
  REQUIRE(s.size() == 12);
  CHECK(s.run.scenario == "tiny");
  CHECK(s.slope_length == 10);
  CHECK(s.slope_width == 5);
  CHECK(s.dt == Approx(0.01));
  CHECK(s.rain_intensity == 1);
  CHECK(s.event_count == 0);
  // Fig. 1 grid: particle id = i * ny + j at ((i + 1/2) a, (j + 1/2) a).
  CHECK(s.x[7] == Approx(2.5));  // i = 2, j = 1
  CHECK(s.y[7] == Approx(1.5));
  for (int i = 0; i < s.size(); ++i) {
    CHECK(s.status[i] == engine::ParticleStatus::kResting);
    CHECK(s.speed(i) == 0);
    CHECK(s.water_ratio[i] == 0);
  }
  CHECK(s.surface_nx == 10);
  CHECK(s.surface_ny == 5);
  REQUIRE(s.surface_cohesion.size() == 50);
  // Cohesion c + noise * u with u in [0, 1): Table 1's 0.01 + epsilon.
  for (double c : s.surface_cohesion) {
    CHECK(c >= p.cohesion);
    CHECK(c < p.cohesion + p.cohesion_noise);
  }
  // Local mu_s = mu_s^(0) (dry, t = 0) times the factor of the cell under the particle.
  const int cx = 2, cy = 1;  // particle 7 at (2.5, 1.5) with 1 x 1 surface cells
  CHECK(s.static_friction[7] == Approx(p.static_friction_dry * s.surface_friction_factor[cx * 5 + cy]));
  CHECK(s.cohesion[7] == Approx(s.surface_cohesion[cx * 5 + cy]));
  CHECK(s.static_friction_base == Approx(p.static_friction_dry));
}

TEST_CASE("factor of safety of an isolated particle follows Eq. 2", "[snapshot]") {
  // One particle: no interaction, so |F^(a)| = m g sin(alpha) and the resisting side is
  // mu_s m g cos(alpha) + c'.
  engine::Params p = small_params();
  p.grid_nx = 1;
  p.grid_ny = 1;
  const engine::Simulation sim(p);
  const tui::Snapshot s = tui::make_snapshot(sim, {});
  const double a = p.slope_angle * std::acos(-1.0) / 180;
  const double w = p.mass * p.gravity;
  const double expected = (s.static_friction[0] * w * std::cos(a) + s.cohesion[0]) / (w * std::sin(a));
  CHECK(s.safety[0] == Approx(expected).epsilon(1e-9));
}

TEST_CASE("fill_snapshot tracks the run as it advances", "[snapshot]") {
  engine::Simulation sim(small_params());
  tui::Snapshot s;
  tui::fill_snapshot(s, sim, {});
  for (int k = 0; k < 3; ++k) sim.step();
  tui::fill_snapshot(s, sim, {});
  CHECK(s.observables.step == 3);
  CHECK(s.observables.dynamics_time == Approx(0.03));
  // Multiplicative rain (Eq. 5) for 3 steps of 0.01 with u < 1e-2: w/m < (1 + 1e-4)^3 - 1.
  for (int i = 0; i < s.size(); ++i) {
    CHECK(s.water_ratio[i] >= 0);
    CHECK(s.water_ratio[i] < std::pow(1 + 1e-4, 3) - 1 + 1e-12);
  }
}
