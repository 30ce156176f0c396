// The Lua side of interventions and assets: cell(x, y) says what the engine says, each call acts
// as its engine command does, hits reach on_event("hit"), and mistakes are named.
#include <catch2/catch.hpp>
#include <cmath>

#include "script_test_support.hpp"

using namespace rainslide;
using script::testing::Run;
using Catch::Matchers::Contains;

namespace {

// A dry 6 x 4 slope, no disorder, nothing slides by itself.
constexpr const char* kQuiet =
    "set { grid_nx = 6, grid_ny = 4, slope_length = 30, slope_width = 4, toe = 20, rain_intensity = 0,\n"
    "      friction_spread = 0, cohesion = 0.01, cohesion_noise = 0 }\n";

}  // namespace

TEST_CASE("cell(x, y) reports the ground, the water and the force balance the engine holds") {
  Run run(std::string(kQuiet) + "function probe() return cell(2.4, 1.6) end\n"
                                "function bare() return cell(25, 1) end\n");
  run.steps(2);
  const engine::Simulation& sim = *run.sim;
  const std::string got = run.line(
      "local c = probe(); return string.format('%d %.17g %.17g %.17g %.17g %s', c.particle, "
      "c.cohesion, c.factor_of_safety, c.infinite_slope_factor_of_safety, c.slope, "
      "tostring(c.held_by_wall))");
  // The particle nearest (2.4, 1.6) on the 1-spaced grid is the one at (2.5, 1.5): id 2 * 4 + 1.
  const int i = 9;
  char want[256];
  std::snprintf(want, sizeof want, "%d %.17g %.17g %.17g %.17g false", i, sim.surface().cohesion(2, 1),
                sim.factor_of_safety(i), sim.infinite_slope_factor_of_safety(i),
                sim.params().slope_angle);
  CHECK_THAT(got, Contains(want));
  // Beyond the toe the ground is flat, and no particle stands there.
  CHECK_THAT(run.line("local c = bare(); return tostring(c.slope) .. ' ' .. tostring(c.particle)"),
             Contains("0.0 nil"));
  CHECK_THROWS_WITH(run.line("cell(40, 1)"), Contains("outside the slope"));
}

TEST_CASE("roots, add_load, drain, wall and cut act as their commands, undo takes back the last") {
  Run run(std::string(kQuiet) +
          "roots { x = 0, y = 0, w = 2, h = 4, cohesion = 0.02 }  -- at the top: at the start\n");
  run.steps(1);
  CHECK(run.sim->surface().cohesion(0, 0) == Approx(0.03));
  CHECK(run.sim->surface().cohesion(3, 0) == Approx(0.01));
  run.line("add_load { x = 0, y = 0, w = 1, h = 4, mass = 2e-4 }");
  CHECK(run.sim->particles().dry_mass[0] == Approx(3e-4));
  run.line("drain { x = 0, y = 0, w = 6, h = 4 }");
  CHECK(run.sim->interventions().applied.back().what.amount == 0.2);  // the default level
  run.line("wall { x = 10 }");
  CHECK(run.sim->interventions().applied.back().what.region.h == 4);  // across the whole width
  run.line("cut { x = 5, y = 0, w = 1, h = 4 }");
  CHECK(run.sim->observables().on_slope == 24);  // observables are the last step's
  run.steps(1);
  CHECK(run.sim->observables().on_slope == 20);
  CHECK(run.sim->observables().removed == 4);
  CHECK(run.sim->interventions().applied.size() == 5);
  for (int k = 0; k < 5; ++k) run.line("undo()");
  CHECK(run.sim->interventions().applied.empty());
  CHECK(run.sim->surface().cohesion(0, 0) == 0.01);
  CHECK(run.sim->particles().dry_mass[0] == 1e-4);
  CHECK_THROWS_WITH(run.line("undo()"), Contains("no intervention"));
  CHECK_THROWS_WITH(run.line("add_load { x = 0, y = 0, w = 1, h = 4 }"), Contains("add_load{}: mass is missing"));
  CHECK_THROWS_WITH(run.line("drain { x = 0, y = 0, w = 1, h = 4, level = 3 }"), Contains("[0, 1]"));
  CHECK_THROWS_WITH(run.line("wall { x = 99 }"), Contains("inside the slope"));
  CHECK_THROWS_WITH(run.line("asset { x = 0, y = 0, w = 1, h = 1 }"), Contains("name"));
}

TEST_CASE("on_event(\"hit\") hears an avalanche reach an asset, hits() lists it") {
  // A slope that fails at once (mu_s below tan 34) above a house in the runout.
  Run run(
      "set { grid_nx = 4, grid_ny = 2, slope_length = 30, slope_width = 2, toe = 10, rain_intensity = 0,\n"
      "      slope_angle = 34, friction_spread = 0, cohesion = 0, cohesion_noise = 0,\n"
      "      static_friction_dry = 0.5, static_friction_wet = 0.5,\n"
      "      dynamic_friction_dry = 0.3, dynamic_friction_wet = 0.3 }\n"
      "asset { name = 'house', x = 12, y = 0, w = 3, h = 2 }\n"
      "asset { name = 'shed', x = 26, y = 0, w = 2, h = 2 }\n"
      "heard = {}\n"
      "on_event('hit', function(h) heard[#heard + 1] = h.asset .. ' ' .. h.event .. ' ' .. "
      "tostring(h.kinetic_energy > 0) end)\n");
  run.steps(1500);
  REQUIRE_FALSE(run.sim->hits().empty());
  CHECK(run.sim->interventions().assets[0].name == "house");
  CHECK_THAT(run.line("return heard[1]"), Contains("house 0 true"));
  CHECK_THAT(run.line("return #hits() == #heard"), Contains("true"));
  CHECK_THAT(run.line("return hits()[1].particles"),
             Contains(std::to_string(run.sim->hits()[0].particles)));
}
