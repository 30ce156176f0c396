// Invalid parameters are rejected up front with a message naming the parameter.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "engine/pair_potential.hpp"
#include "engine/param_table.hpp"
#include "engine/simulation.hpp"

using namespace rainslide;
using Catch::Matchers::Contains;
using engine::Real;

namespace {

template <class Change>
void rejects(Change change, const std::string& name) {
  engine::Params p;
  change(p);
  CHECK_THROWS_WITH(engine::validate(p), Contains(name));
  CHECK_THROWS_AS(engine::Simulation(p), std::invalid_argument);
}

}  // namespace

TEST_CASE("bad parameters are rejected and named") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  rejects([](auto& p) { p.mass = -1e-4; }, "parameter mass");
  rejects([](auto& p) { p.radius = 0; }, "parameter radius");
  rejects([&](auto& p) { p.slope_angle = nan; }, "parameter slope_angle");
  rejects([&](auto& p) { p.epsilon = nan; }, "parameter epsilon");
  rejects([](auto& p) { p.dt = 0; }, "parameter dt");
  rejects([](auto& p) { p.dt = -0.01; }, "parameter dt");
  rejects([](auto& p) { p.static_friction_wet = 2; }, "parameter static_friction_wet");
  rejects([](auto& p) { p.dynamic_friction_dry = 1.5; }, "parameter dynamic_friction_dry");
  rejects([](auto& p) { p.grid_nx = 200; }, "parameter slope_length");
  rejects([](auto& p) { p.friction_spread = 1; }, "parameter friction_spread");
  rejects([](auto& p) { p.rain_intensity = -1; }, "parameter rain_intensity");
  rejects([&](auto& p) { p.cohesion = std::numeric_limits<double>::infinity(); }, "parameter cohesion");
}

TEST_CASE("the defaults and every preset are valid - an unknown preset lists the known ones") {
  for (const auto& name : engine::preset_names()) CHECK_NOTHROW(engine::validate(engine::preset(name)));
  CHECK_THROWS_WITH(engine::preset("sim9"), Contains("unknown preset 'sim9'") && Contains("sim1b"));
  CHECK(engine::preset("sim2").cohesion == 1.0);              // Table 1
  CHECK(engine::preset("sim3").static_friction_dry == 0.85);  // Table 1
  CHECK(engine::preset_rain_stop_time("sim1b") == 20);
}

TEST_CASE("readings: the defaults are Sim 1 under the effective reading; each reading is what it says") {
  const engine::Params defaults;
  const engine::Params sim1 = engine::preset("sim1", "effective");
  for (const auto& info : engine::param_table()) {
    CAPTURE(info.name);
    CHECK(engine::param_to_string(engine::get_param(defaults, info.name)) ==
          engine::param_to_string(engine::get_param(sim1, info.name)));
  }
  const engine::Params paper = engine::preset("sim1", "paper");
  CHECK(paper.gravity == 9.81);
  CHECK(paper.hydrology == engine::Hydrology::kUnbounded);
  CHECK(paper.rain_mode == engine::RainMode::kMultiplicative);
  CHECK(paper.friction_driver == engine::FrictionDriver::kWetting);
  CHECK(engine::effective_epsilon(paper) == 1e-3);
  const engine::Params cgs = engine::preset("sim3", "cgs");
  CHECK(cgs.gravity == 981);
  CHECK(cgs.friction_driver == engine::FrictionDriver::kWetting);
  CHECK(cgs.static_friction_wet == 0.4);  // Table 1, row 3
  for (const auto& reading : engine::reading_names())
    for (const auto& name : engine::preset_names())
      CHECK_NOTHROW(engine::validate(engine::preset(name, reading)));
  CHECK_THROWS_WITH(engine::preset("sim1", "metric"),
                    Contains("unknown reading 'metric'") && Contains("effective"));
}

TEST_CASE("contact strength: eps makes a contact carry that many dry weights at 0.9 x 2r") {
  engine::Params p;
  const engine::PairPotential v{p.potential, engine::effective_epsilon(p), engine::effective_sigma(p),
                                p.cutoff, false};
  const Real r = 0.9 * 2 * p.radius;
  CHECK(v.force_over_r(r * r) * r == Approx(p.contact_strength * p.mass * p.gravity).epsilon(1e-12));
  // By hand for 12-6 with the minimum at 2r = 1: F(0.9) = (24 eps / 0.9) (2 s^12 - s^6),
  // s^6 = 1 / (2 * 0.9^6).
  const double s6 = 1 / (2 * std::pow(0.9, 6));
  const double by_hand = p.contact_strength * p.mass * p.gravity / (24 / 0.9 * (2 * s6 * s6 - s6));
  CHECK(engine::effective_epsilon(p) == Approx(by_hand).epsilon(1e-12));
  p.gravity = 0;
  p.units = engine::Units::kModel;
  CHECK_THROWS_WITH(engine::validate(p), Contains("parameter epsilon"));
}

TEST_CASE("parameters whose meaning changed are refused with the name that replaced them") {
  engine::Params p;
  CHECK_THROWS_WITH(engine::set_param(p, "lubrication", std::string("rain")),
                    Contains("friction_driver") && Contains("wetting"));
  CHECK_THROWS_WITH(engine::set_param_from_string(p, "rain_mass_rate", "1e-4"),
                    Contains("rain_rate") && Contains("mass"));
  engine::Simulation sim(p);
  CHECK_THROWS_WITH(sim.apply(engine::SetParam{"lubrication", std::string("time")}),
                    Contains("friction_driver"));
  CHECK_THROWS_WITH(engine::set_param(p, "gravty", 9.81), Contains("did you mean 'gravity'"));
}

TEST_CASE("parameters by name: types - choices - suggestions") {
  engine::Params p;
  engine::set_param(p, "slope_angle", 40.0);
  CHECK(p.slope_angle == 40);
  engine::set_param_from_string(p, "rain_mode", "additive");
  CHECK(p.rain_mode == engine::RainMode::kAdditive);
  engine::set_param_from_string(p, "time_scale_separation", "false");
  CHECK_FALSE(p.time_scale_separation);
  CHECK_THROWS_WITH(engine::set_param(p, "slope_angel", 3.0),
                    Contains("unknown parameter 'slope_angel'") && Contains("slope_angle"));
  CHECK_THROWS_WITH(engine::set_param(p, "grid_nx", 2.5), Contains("grid_nx") && Contains("whole"));
  CHECK_THROWS_WITH(engine::set_param(p, "rain_mode", std::string("drizzle")),
                    Contains("rain_mode") && Contains("multiplicative"));
  CHECK_THROWS_WITH(engine::set_param_from_string(p, "mass", "heavy"), Contains("mass"));
  CHECK(engine::nearest_param("cohesoin") == "cohesion");
  for (const auto& info : engine::param_table())  // every entry round-trips through get/set
    CHECK_NOTHROW(engine::set_param(p, info.name, engine::get_param(p, info.name)));
}

TEST_CASE("run-time changes are validated and limited to run-time parameters") {
  engine::Params p;
  p.grid_nx = p.grid_ny = 4;
  engine::Simulation sim(p);
  CHECK_THROWS_WITH(sim.apply(engine::SetParam{"mass", 1.0}), Contains("cannot change during a run"));
  CHECK_THROWS_WITH(sim.apply(engine::SetParam{"slope_angle", 95.0}), Contains("slope_angle"));
  CHECK(sim.params().slope_angle == p.slope_angle);  // unchanged after the rejection
  sim.apply(engine::SetParam{"slope_angle", 30.0});
  CHECK(sim.params().slope_angle == 30);
  CHECK_THROWS_WITH(sim.apply(engine::SetRainIntensity{-2}), Contains("rain_intensity"));
  Eigen::ArrayXXd wrong(2, 2);
  wrong.setZero();
  CHECK_THROWS_WITH(sim.apply(engine::PaintSurface{engine::SurfaceField::kCohesion, wrong}),
                    Contains("expected"));
}

TEST_CASE("a painted field is what the particle standing on it feels") {
  engine::Params p;
  p.grid_nx = 10;
  p.grid_ny = 5;
  p.slope_length = 20;
  p.slope_width = 5;
  p.toe = -1;  // no runout zone on this short slope
  engine::Simulation sim(p);
  Eigen::ArrayXXd cohesion = sim.surface().cohesion;
  cohesion(7, 3) = 0.123;  // the cell under the particle at (7.5, 3.5): id 7 * 5 + 3
  sim.apply(engine::PaintSurface{engine::SurfaceField::kCohesion, cohesion});
  CHECK(sim.cohesion_at(7 * 5 + 3) == 0.123);
  CHECK(sim.cohesion_at(3 * 5 + 7 % 5) != 0.123);
}

TEST_CASE("sizes are checked in 64 bits against the stated maxima before anything is allocated") {
  const auto& limits = engine::kSizeLimits;
  // The 65536 x 65537 grid: the product wraps int; 64 bits name it exactly.
  engine::Params p;
  p.grid_nx = 65536;
  p.grid_ny = 65537;
  p.slope_length = 65536;
  p.slope_width = 65537;
  CHECK_THROWS_WITH(engine::validate(p), Contains("grid_nx * grid_ny = 4295032832 particles") &&
                                             Contains("at most 4000000") &&
                                             Contains("lower grid_nx or grid_ny"));
  CHECK_THROWS_AS(engine::Simulation(p), std::invalid_argument);
  p = engine::Params{};
  p.grid_nx = 1000000000;
  p.slope_length = 1e9;
  CHECK_THROWS_WITH(engine::validate(p), Contains("grid_nx * grid_ny = 50000000000 particles"));
  // Exactly at the maximum passes the size check (the rest of the parameters are valid).
  p = engine::Params{};
  p.grid_nx = 2000;
  p.grid_ny = 2000;
  p.slope_length = 2000;
  p.slope_width = 2000;
  REQUIRE(std::int64_t{p.grid_nx} * p.grid_ny == limits.particles);
  CHECK_NOTHROW(engine::validate(p));
  p.grid_ny = 2001;
  p.slope_width = 2001;
  CHECK_THROWS_WITH(engine::validate(p), Contains("4002000 particles"));

  // 2^32 linked cells of side cutoff (the CellList wrap), and 2^32 surface cells.
  p = engine::Params{};
  p.slope_length = 65536;
  p.slope_width = 65536;
  CHECK_THROWS_WITH(engine::validate(p), Contains("slope_length / cutoff * slope_width / cutoff = "
                                                  "4294967296 cells"));
  p.cutoff = 16;  // 4096 x 4096 = 2^24 cells: the maximum; the surface cells now exceed theirs
  REQUIRE(engine::cell_count(p.slope_length, p.cutoff, false) *
              engine::cell_count(p.slope_width, p.cutoff, false) == limits.cells);
  CHECK_THROWS_WITH(engine::validate(p), Contains("surface_cell") && Contains("4294967296 surface"));
  p.surface_cell = 4096;  // the 16 x 16 surface grid passes
  CHECK_NOTHROW(engine::validate(p));
  p = engine::Params{};
  p.surface_cell = 1e-3;  // 1e5 x 5e4 = 5e9 cells: the bad_alloc
  CHECK_THROWS_WITH(engine::validate(p), Contains("5000000000 surface cells") &&
                                             Contains("raise surface_cell"));
  p.surface_cell = 1e-300;  // the ratio overflows the count: still refused, not wrapped
  CHECK_THROWS_WITH(engine::validate(p), Contains("surface cells"));
  // The count rounds as the arrays do: floor for the cell list, ceil for the surface.
  CHECK(engine::cell_count(100.5, 1, false) == 100);
  CHECK(engine::cell_count(100.5, 1, true) == 101);
  CHECK(engine::cell_count(0.5, 1, false) == 1);
}

TEST_CASE("rain and dt are bounded where the model stops meaning anything") {
  const auto& bounds = engine::kModelBounds;
  rejects([](auto& p) { p.rain_intensity = 1e308; }, "parameter rain_intensity = 1e+308");
  rejects([&](auto& p) { p.rain_intensity = bounds.max_rain_intensity * 1.001; },
          "parameter rain_intensity");
  // The reproducers: a step adding 1000 dry masses of water, and 1e300.
  rejects([](auto& p) { p.rain_rate = 1e3, p.rain_intensity = 100; },
          "rain_intensity * rain_rate * dt = 1000");
  rejects([](auto& p) { p.rain_rate = 1e300; }, "parameter rain_rate = 1e+300");
  rejects([](auto& p) { p.dt = 1e-300; }, "parameter dt = 1e-300");
  rejects([&](auto& p) { p.dt = bounds.max_dt * 1.01; }, "parameter dt");
  engine::Params p;
  p.dt = bounds.min_dt;
  CHECK_NOTHROW(engine::validate(p));
  p.dt = 0.01;
  p.rain_intensity = bounds.max_rain_intensity;
  p.rain_rate = bounds.max_intake_per_step / (p.rain_intensity * p.dt);  // exactly at the bound
  CHECK_NOTHROW(engine::validate(p));
  // A run-time change goes through the same check (Lua rain() is SetRainIntensity).
  engine::Simulation sim(engine::Params{});
  CHECK_THROWS_WITH(sim.apply(engine::SetRainIntensity{1e308}), Contains("rain_intensity"));
  CHECK(sim.params().rain_intensity == 1);
}
