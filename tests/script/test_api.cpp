// Each scenario API call exercised from Lua snippets, checked against the engine's own state.
#include <cmath>

#include "engine/param_table.hpp"
#include "script_test_support.hpp"

using rainslide::script::Scenario;
using namespace rainslide::script::testing;

TEST_CASE("scenario{} names the run - picks a preset - a horizon and a seed") {
  auto s = Scenario::load_string(
      R"(scenario { name = "demo", preset = "sim3", horizon = 123, seed = 99 })",
      "scenarios/x.lua", test_options());
  CHECK(s->name() == "demo");
  CHECK(s->until() == 123);
  CHECK(s->params().seed == 99);
  CHECK(s->params().static_friction_dry == 0.85);
}

TEST_CASE("a horizon past 1e6 is refused at its line, as --until is") {
  CHECK_THROWS_WITH(Scenario::load_string("scenario { horizon = 2e6 }", "scenarios/h.lua", test_options()),
                    Catch::Matchers::Contains("scenarios/h.lua:1:") &&
                        Catch::Matchers::Contains("longer than the longest horizon, 1e6"));
  CHECK(Scenario::load_string("scenario { horizon = 1e6 }", "scenarios/h.lua", test_options())->until() == 1e6);
}

TEST_CASE("without scenario{} the name is the file stem and the horizon 3000") {
  auto s = Scenario::load_string("", "scenarios/my_lesson.lua", test_options());
  CHECK(s->name() == "my_lesson");
  CHECK(s->until() == 3000);
  CHECK(s->params().cohesion == rainslide::engine::Params{}.cohesion);
}

TEST_CASE("the seed option overrides the script's seed") {
  auto options = test_options();
  options.seed = 5;
  auto s = Scenario::load_string("scenario { seed = 7 }\nset { seed = 8 }", "s.lua", options);
  CHECK(s->params().seed == 5);
}

TEST_CASE("set{} at the top level sets parameters of every kind") {
  auto s = Scenario::load_string(
      R"(set { slope_angle = 30, grid_nx = 7, time_scale_separation = false, rain_mode = "additive" })",
      "s.lua", test_options());
  const auto p = s->params();
  CHECK(p.slope_angle == 30);
  CHECK(p.grid_nx == 7);
  CHECK(p.time_scale_separation == false);
  CHECK(p.rain_mode == rainslide::engine::RainMode::kAdditive);
}

TEST_CASE("param() reads parameters at the top level and during the run") {
  Run run(std::string(kSmall) + R"(
set { slope_angle = 33 }
say(tostring(param("slope_angle")))
say(param("lateral"))
on_start(function() set { slope_angle = 41 }; say(tostring(param("slope_angle"))) end)
)");
  run.steps(1);
  REQUIRE(run.messages.size() == 3);
  CHECK(run.messages[0] == "33.0");
  CHECK(run.messages[1] == "open");
  CHECK(run.messages[2] == "41.0");
  CHECK(run.sim->params().slope_angle == 41);
}

TEST_CASE("set{} during the run applies several runtime parameters in a working order") {
  // Lowering both dry and wet friction below the old wet value needs the wet one first.
  Run run(std::string(kSmall) + R"(
at(0.02, function() set { static_friction_dry = 0.6, static_friction_wet = 0.5,
                          dynamic_friction_dry = 0.4, dynamic_friction_wet = 0.3 } end)
)");
  run.steps(3);
  CHECK(run.sim->params().static_friction_dry == 0.6);
  CHECK(run.sim->params().static_friction_wet == 0.5);
  CHECK(run.sim->params().dynamic_friction_wet == 0.3);
}

TEST_CASE("rain() sets the intensity - at the top level it is the initial value") {
  Run run(std::string(kSmall) + "rain(0.5)\nat(0.03, function() rain(0) end)");
  CHECK(run.sim->params().rain_intensity == 0.5);
  run.steps(2);
  CHECK(run.sim->params().rain_intensity == 0.5);
  run.steps(1);
  CHECK(run.sim->params().rain_intensity == 0);
}

TEST_CASE("hyetograph{} is a step function of the rain clock") {
  Run run(std::string(kSmall) + "hyetograph { {0, 2}, {0.05, 0.5}, {0.1, 0} }");
  CHECK(run.sim->params().rain_intensity == 2);
  run.steps(4);
  CHECK(run.sim->params().rain_intensity == 2);
  run.steps(1);  // rain_time 0.05
  CHECK(run.sim->params().rain_intensity == 0.5);
  run.steps(5);
  CHECK(run.sim->params().rain_intensity == 0);
}

TEST_CASE("at() runs once at the first step whose rain time reaches t") {
  Run run(std::string(kSmall) + R"(at(0.05, function() say("%d %.2f", clock.step, clock.rain) end))");
  run.steps(10);
  REQUIRE(run.messages.size() == 1);
  CHECK(run.messages[0] == "5 0.05");
}

TEST_CASE("at() on the dynamics clock") {
  Run run(std::string(kSmall) + R"(at(0.03, function() say("%d", clock.step) end, "dynamics"))");
  run.steps(5);
  REQUIRE(run.messages.size() == 1);
  CHECK(run.messages[0] == "3");
}

TEST_CASE("every() runs at each multiple of the interval") {
  Run run(std::string(kSmall) + R"(every(0.03, function() say("%d", clock.step) end))");
  run.steps(10);
  CHECK(run.messages == std::vector<std::string>{"3", "6", "9"});
}

TEST_CASE("when() runs its action once - the first time the condition holds") {
  Run run(std::string(kSmall) + R"(when(function() return clock.step >= 4 end, function() say("now %d", clock.step) end))");
  run.steps(10);
  CHECK(run.messages == std::vector<std::string>{"now 4"});
}

TEST_CASE("on_step() runs after every step - on_start() before the first") {
  Run run(std::string(kSmall) + R"(
on_start(function() say("start %d", clock.step) end)
on_step(function() say("step %d", clock.step) end))");
  run.steps(2);
  CHECK(run.messages == std::vector<std::string>{"start 0", "step 1", "step 2"});
}

TEST_CASE("on_event() sees each avalanche start and end with its record") {
  // Dry sand (no cohesion) on a slope steeper than the dry friction: it slides at once.
  Run run(R"(
set { grid_nx = 3, grid_ny = 3, cohesion = 0, cohesion_noise = 0, slope_angle = 60, toe = 5, slope_length = 12 }
on_event("start", function(ev) say("start %d %d", ev.id, ev.first_particle) end)
on_event("end", function(ev) say("end %d %s %d", ev.id, tostring(ev.ongoing), ev.particles) end)
)");
  run.steps(3000);
  REQUIRE(!run.sim->events().empty());
  const auto& first = run.sim->events().front();
  REQUIRE(run.messages.size() >= 1);
  CHECK(run.messages[0] == "start 0 " + std::to_string(first.first_particle));
  REQUIRE(!first.ongoing());  // 3000 steps are enough for the pile to come to rest or leave
  REQUIRE(run.messages.size() >= 2);
  CHECK(run.messages[1] == "end 0 false " + std::to_string(first.particles));
}

TEST_CASE("a lesson waits on the clock - on conditions and for steps") {
  Run run(std::string(kSmall) + R"(
lesson(function()
  say("begin %d", clock.step)
  wait_until(0.03)
  say("until %d", clock.step)
  wait(0.02)
  say("wait %d", clock.step)
  wait_for(function() return clock.step >= 8 end)
  say("for %d", clock.step)
  coroutine.yield()
  say("yield %d", clock.step)
  pause()
end))");
  run.steps(12);
  CHECK(run.messages ==
        std::vector<std::string>{"begin 0", "until 3", "wait 5", "for 8", "yield 9"});
  CHECK(run.pauses == 1);
}

TEST_CASE("wait_event() returns the avalanche that started") {
  Run run(R"(
set { grid_nx = 2, grid_ny = 2, cohesion = 0, cohesion_noise = 0, slope_angle = 60 }
lesson(function()
  local ev = wait_event()
  say("event %d at %.2f", ev.id, ev.trigger_time)
  stop()
end))");
  run.steps(100);
  REQUIRE(run.stopped);
  REQUIRE(!run.sim->events().empty());
  char expected[64];
  std::snprintf(expected, sizeof expected, "event 0 at %.2f", run.sim->events()[0].trigger_time);
  CHECK(run.messages == std::vector<std::string>{expected});
}

TEST_CASE("clock and state read the simulation's observables") {
  Run run(std::string(kSmall) + R"(
on_step(function()
  say("%d %.17g %.17g %.17g %d %d %d", clock.step, clock.rain, clock.dynamics, state.total_water,
      state.moving, state.left, state.particles)
end))");
  run.steps(3);
  const auto& o = run.sim->observables();
  char expected[256];
  std::snprintf(expected, sizeof expected, "%d %.17g %.17g %.17g %d %d %d", 3, o.rain_time,
                o.dynamics_time, o.total_water, o.moving, o.left, 16);
  CHECK(run.messages.back() == expected);
  // The slope's mean effective mu_s, computed here from the surface field under each particle:
  // mu_s f(x, y) (1 - r_u) over the particles on the slope.
  {
    const auto& p = run.sim->particles();
    const auto& surface = run.sim->surface();
    const bool effective = run.sim->params().friction_driver ==
                           rainslide::engine::FrictionDriver::kEffectiveStress;
    double sum = 0;
    int on_slope = 0;
    for (int i = 0; i < p.size(); ++i) {
      if (p.status[i] == rainslide::engine::ParticleStatus::kLeft) continue;
      const double f = surface.friction_factor(surface.cell_x(p.x[i]), surface.cell_y(p.y[i]));
      sum += f * (1 - (effective ? p.pore_pressure_ratio[i] : 0.0));
      ++on_slope;
    }
    REQUIRE(on_slope == 16);
    const double expected = run.sim->static_friction() * sum / on_slope;
    const double got = std::stod(run.line("string.format('%.17g', state.mean_static_friction)"));
    CHECK(got == Approx(expected).epsilon(1e-12));
    CHECK(got != Approx(run.sim->static_friction()).epsilon(1e-9));  // the field is not uniform
  }
  CHECK(std::stod(run.line("state.kinetic_energy")) == o.kinetic_energy);
  CHECK(std::stod(run.line("clock.dt")) == run.sim->params().dt);
}

TEST_CASE("particle(id) gives position - velocity - masses - status and factor of safety") {
  Run run{std::string(kSmall)};
  run.steps(2);
  const int id = 5;
  const auto& p = run.sim->particles();
  CHECK(std::stod(run.line("particle(5).x")) == p.x[id]);
  CHECK(std::stod(run.line("particle(5).y")) == p.y[id]);
  // Water and masses against the engine's particle arrays; two steps of rain have wetted it.
  REQUIRE(p.water[id] > 0);
  CHECK(std::stod(run.line("string.format('%.17g', particle(5).water)")) == p.water[id]);
  CHECK(std::stod(run.line("string.format('%.17g', particle(5).mass)")) == p.dry_mass[id]);
  CHECK(std::stod(run.line("string.format('%.17g', particle(5).total_mass)")) ==
        p.dry_mass[id] + p.water[id]);
  CHECK(run.line("particle(5).status") == "resting");
  CHECK(run.line("particle(5).moving") == "false");
  CHECK(std::abs(std::stod(run.line("particle(5).factor_of_safety")) - run.sim->factor_of_safety(id)) <
        1e-9 * run.sim->factor_of_safety(id));
  CHECK(run.line("particle(5).id") == "5");
}

TEST_CASE("events() lists the catalog - last_event() the newest - triggers() every trigger") {
  Run run(R"(set { grid_nx = 2, grid_ny = 2, cohesion = 0, cohesion_noise = 0, slope_angle = 60 })");
  CHECK(run.line("#events()") == "0");
  CHECK(run.line("last_event()") == "nil");
  run.steps(50);
  const auto& events = run.sim->events();
  REQUIRE(!events.empty());
  CHECK(run.line("#events()") == std::to_string(events.size()));
  CHECK(run.line("events()[1].first_particle") == std::to_string(events[0].first_particle));
  CHECK(run.line("last_event().id") == std::to_string(events.back().id));
  CHECK(run.line("#triggers()") == std::to_string(run.sim->triggers().size()));
}

TEST_CASE("paint() sets a surface field from a function of (x - y - old value)") {
  Run run(R"(
set { grid_nx = 2, grid_ny = 2, slope_length = 4, slope_width = 3, toe = -1 }
paint("cohesion", function(x, y) return x + 10 * y end)
)");
  const auto& c = run.sim->surface().cohesion;
  REQUIRE(c.rows() == 4);
  REQUIRE(c.cols() == 3);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) CHECK(c(i, j) == (i + 0.5) + 10 * (j + 0.5));
  const double before = run.sim->surface().friction_factor(1, 1);
  run.line("paint('friction_factor', function(x, y, old) if x < 2 then return old * 2 end end)");
  CHECK(run.sim->surface().friction_factor(1, 1) == before * 2);
}

TEST_CASE("say - print - pause - stop and export reach the app") {
  Run run(std::string(kSmall) + R"(
at(0.01, function()
  say("plain")
  say("%d-%s", 4, "x")
  print("a", 1, true, nil)
  export.csv()
  export.plots("fig_5")
  export:csv("again")
  pause()
end)
at(0.02, function() stop() end)
at(0.03, function() say("never") end))");
  run.steps(10);
  CHECK(run.messages == std::vector<std::string>{"plain", "4-x", "a\t1\ttrue\tnil"});
  REQUIRE(run.exports.size() == 3);
  CHECK(run.exports[0].kind == "csv");
  CHECK(run.exports[0].name.empty());
  CHECK(run.exports[1].kind == "plots");
  CHECK(run.exports[1].name == "fig_5");
  CHECK(run.exports[2].name == "again");
  CHECK(run.pauses == 1);
  CHECK(run.stopped);
  CHECK(run.sim->observables().step == 2);
}

TEST_CASE("analytic.trigger_time is Eq. 18 for the current or given parameters") {
  Run run{std::string(kSmall)};
  const double a = 40 * M_PI / 180;
  const double m = 0.01, g = 981, c = 0.1, mu0 = 1.15, mu_inf = 0.45, w0 = 0.01;
  const double expected =
      -std::log((std::tan(a) - c / (m * g * std::cos(a)) - mu_inf) / (mu0 - mu_inf)) / w0;
  const double got = std::stod(run.line(
      "string.format('%.17g', analytic.trigger_time{ slope_angle = 40, mass = 0.01, cohesion = 0.1,"
      " static_friction_dry = 1.15, static_friction_wet = 0.45, lubrication_rate = 0.01 })"));
  CHECK(std::abs(got - expected) < 1e-9 * expected);
}

TEST_CASE("scenario{ reading = ... } starts from that reading; the option overrides it") {
  auto paper = Scenario::load_string("scenario { preset = 'sim3', reading = 'paper' }",
                                     "scenarios/r.lua", test_options());
  CHECK(paper->reading() == "paper");
  CHECK(paper->params().gravity == 9.81);
  CHECK(paper->params().static_friction_dry == 0.85);  // still Sim 3
  auto options = test_options();
  options.reading = "cgs";
  auto cgs = Scenario::load_string("scenario { preset = 'sim1', reading = 'paper' }",
                                   "scenarios/r.lua", options);
  CHECK(cgs->reading() == "cgs");
  CHECK(cgs->params().gravity == 981);
  CHECK(cgs->params().friction_driver == rainslide::engine::FrictionDriver::kWetting);
  CHECK_THROWS_WITH(Scenario::load_string("scenario { reading = 'metric' }", "scenarios/r.lua",
                                          test_options()),
                    Catch::Matchers::Contains("unknown reading 'metric'"));
}

TEST_CASE("state and particle() carry the water, the pore pressure and both factors of safety") {
  Run run(std::string(kSmall) + "set { initial_saturation = 0.5 }");
  run.steps(3);
  const auto& slope = run.sim->slope_state();
  CHECK(std::stod(run.line("string.format('%.17g', state.mean_saturation)")) ==
        slope.mean_saturation);
  CHECK(std::stod(run.line("string.format('%.17g', state.min_factor_of_safety)")) ==
        slope.min_factor_of_safety);
  CHECK(run.line("state.below_one") == std::to_string(slope.below_one));
  // particle 5 by hand: saturation w / (C m), and its two factors of safety
  const auto& p = run.sim->particles();
  const double saturation = p.water[5] / (run.sim->params().water_capacity * p.dry_mass[5]);
  CHECK(std::stod(run.line("string.format('%.17g', particle(5).saturation)")) ==
        Approx(saturation).epsilon(1e-15));
  CHECK(std::stod(run.line("string.format('%.17g', particle(5).pore_pressure_ratio)")) ==
        p.pore_pressure_ratio[5]);
  CHECK(std::stod(run.line("string.format('%.17g', particle(5).infinite_slope_factor_of_safety)")) ==
        run.sim->infinite_slope_factor_of_safety(5));
}

TEST_CASE("analytic.trigger_time_saturated is Eq. 18 with r_u, written out here") {
  Run run{std::string(kSmall)};
  // A saturated block W = m (1 + C) g; fails when mu (1 - r_u) cos a W + c = W sin a, with
  // r_u = r_sat (1 - e^{-t / tau}).
  const double a = 35 * M_PI / 180, m = 1e-4, C = 0.3, g = 981, c = 0.01, mu = 1.15;
  const double r_sat = 0.52, tau = 1000;
  const double w = m * (1 + C) * g;
  const double failing = 1 - (std::tan(a) - c / (w * std::cos(a))) / mu;
  const double expected = -tau * std::log(1 - failing / r_sat);
  const double got = std::stod(run.line(
      "string.format('%.17g', analytic.trigger_time_saturated{ slope_angle = 35 })"));
  CHECK(got == Approx(expected).epsilon(1e-12));
  // Unknown keys are named with the nearest one.
  CHECK_THROWS_WITH(run.line("analytic.factor_of_safety{ tt = 1 }"),
                    Catch::Matchers::Contains("unknown key 'tt'") &&
                        Catch::Matchers::Contains("'t'"));
  CHECK_THROWS_WITH(run.line("analytic.critical_rain_intensity{}"),
                    Catch::Matchers::Contains("give horizon"));
}

TEST_CASE("analytic.critical_rain_intensity brings analytic.factor_of_safety to 1 at the horizon") {
  Run run{std::string(kSmall)};
  const double critical = std::stod(run.line(
      "string.format('%.17g', analytic.critical_rain_intensity{ horizon = 3000, slope_angle = 35 })"));
  REQUIRE(critical > 0);
  REQUIRE(std::isfinite(critical));
  char call[200];
  std::snprintf(call, sizeof call,
                "string.format('%%.17g', analytic.factor_of_safety{ t = 3000, slope_angle = 35, "
                "intensity = %.17g })",
                critical);
  const double fs = std::stod(run.line(call));
  CHECK(fs == Approx(1).epsilon(1e-5));
  // analytic.water: saturation and r_u of the closed form; the soil fills at mean rate
  // I rain_rate / 2 / C per unit time, so at t = 10 with I = 1: S = 10 * 5e-3 / 0.3 (drainage
  // is 1e-3 / s: a 0.5 % correction).
  const std::string both = run.line("string.format('%.6f %.6f', analytic.water{ t = 10 })");
  CHECK(std::stod(both) == Approx(10 * 5e-3 / 0.3).epsilon(0.01));
  // On a gentle slope even the wettest soil holds: no intensity fails it.
  CHECK(run.line("analytic.critical_rain_intensity{ horizon = 3000, slope_angle = 15 } == math.huge") ==
        "true");
  CHECK_THROWS_WITH(run.line("analytic.factor_of_safety{ t = 10, intensity = -1 }"),
                    Catch::Matchers::Contains("intensity"));
}

TEST_CASE("require finds the app's modules and the scenario's own folder") {
  Run run(std::string(kSmall) + R"(
local storms = require "storms"
hyetograph(storms.storm{ start = 0.02, duration = 0.03, intensity = 3 })
say(tostring(require("storms") == storms))
)");
  CHECK(run.sim->params().rain_intensity == 0);
  run.steps(2);
  CHECK(run.messages == std::vector<std::string>{"true"});  // top-level messages come with step 1
  CHECK(run.sim->params().rain_intensity == 3);
  run.steps(3);
  CHECK(run.sim->params().rain_intensity == 0);
  // Modules next to the scenario are found too (narrate lives in lua/, found first).
  auto s = Scenario::load_string("local m = require 'narrate'; assert(type(m.events) == 'function')",
                                 std::string(RAINSLIDE_SOURCE_DIR) + "/scenarios/x.lua",
                                 test_options());
  CHECK(s != nullptr);
}

TEST_CASE("math.random is seeded from the scenario seed - with the engine's generator") {
  auto draw = [](std::uint64_t seed) {
    auto options = test_options();
    options.seed = seed;
    Run run(std::string(kSmall) + "on_start(function() say('%.17g %d', math.random(), math.random(1, 6)) end)",
            "s.lua", options);
    run.steps(1);
    return run.messages.at(0);
  };
  CHECK(draw(3) == draw(3));
  CHECK(draw(3) != draw(4));
  // Independent truth: the first uniform of Rng(seed, kScriptStream).
  rainslide::engine::Rng rng(3, rainslide::engine::kScriptStream);
  char expected[64];
  std::snprintf(expected, sizeof expected, "%.17g", static_cast<double>(rng.next() >> 11) * 0x1.0p-53);
  CHECK(draw(3).rfind(expected, 0) == 0);
}

TEST_CASE("same script and seed give the same run") {
  const std::string code = std::string(kSmall) + R"(
set { cohesion = 0.001 }
every(0.5, function()
  local t = { b = 1, a = 2, c = 3, [1] = 0, z = math.random() }
  local keys = {}
  for k in pairs(t) do keys[#keys + 1] = tostring(k) end
  say(table.concat(keys, ","))
  rain(math.random() * 2)
end)
paint("cohesion", function(x, y, c) return c * (0.5 + math.random()) end))";
  auto run_once = [&] {
    Run run(code);
    run.steps(300);
    return std::make_pair(run.messages, run.sim->observables().total_water);
  };
  const auto a = run_once(), b = run_once();
  CHECK(a.first == b.first);
  CHECK(a.second == b.second);
  CHECK(a.first.at(0) == "1,a,b,c,z");
}

TEST_CASE("the ':' line runs statements and shows expressions") {
  Run run(std::string(kSmall) + "answer = 41");
  CHECK(run.line("answer + 1") == "42");
  CHECK(run.line("x = 3") == "");
  CHECK(run.line("x") == "3");
  CHECK(run.line("{1, 2, name = 'a'}") == "{1, 2, name = \"a\"}");
  run.line("set { slope_angle = 30 }");
  CHECK(run.sim->params().slope_angle == 30);
}
