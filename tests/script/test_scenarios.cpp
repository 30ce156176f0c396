// Each shipped scenario runs headless on a small grid and keeps the promise its comment makes.
#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/param_table.hpp"
#include "script_test_support.hpp"

using rainslide::engine::Params;
using rainslide::script::Scenario;
using namespace rainslide::script::testing;

namespace {

std::string scenario_path(const std::string& name) {
  return std::string(RAINSLIDE_SOURCE_DIR) + "/scenarios/" + name + ".lua";
}

std::unique_ptr<Scenario> load_scenario(const std::string& name) {
  return Scenario::load(scenario_path(name), test_options());
}

// The scenario's parameters with a smaller grid, as `--set grid_nx=...` would give.
Params small(const Scenario& scenario, int nx, int ny) {
  Params p = scenario.params();
  p.grid_nx = nx;
  p.grid_ny = ny;
  return p;
}

// Rain-clock time of the first event, stepping at most until `horizon`; < 0 if none.
double first_trigger(const std::string& name, double horizon) {
  auto scenario = load_scenario(name);
  const Params p = small(*scenario, 8, 8);
  Run run(std::move(scenario), p);
  while (run.sim->events().empty() && run.sim->observables().rain_time < horizon) run.steps(1);
  return run.sim->events().empty() ? -1 : run.sim->events().front().trigger_time;
}

// Eq. 18 written out here, independently of engine::trigger_time.
double eq18(double alpha_deg, double m, double g, double c, double mu0, double mu_inf, double w0) {
  const double a = alpha_deg * M_PI / 180;
  const double argument = (std::tan(a) - c / (m * g * std::cos(a)) - mu_inf) / (mu0 - mu_inf);
  return -std::log(argument) / w0;
}

bool starts_with_comment(const std::string& name) {
  std::ifstream in(scenario_path(name));
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  return first.rfind("-- " + name + ":", 0) == 0 && second.rfind("-- ", 0) == 0;
}

}  // namespace

TEST_CASE("every shipped scenario loads - names itself and opens with what it shows") {
  for (const char* name : {"sim1", "sim1b", "sim2", "sim3", "trigger_vs_slope", "weak_band",
                           "storm_pulses", "tilt_table"}) {
    INFO(name);
    auto scenario = load_scenario(name);
    CHECK(scenario->name() == name);
    CHECK(scenario->until() > 0);
    CHECK(starts_with_comment(name));
    CHECK_NOTHROW(rainslide::engine::validate(scenario->params()));
  }
}

TEST_CASE("sim1 to sim3 carry the parameters of Table 1") {
  CHECK(load_scenario("sim1")->params().cohesion == 0.01);
  CHECK(load_scenario("sim2")->params().cohesion == 1.0);
  const Params sim3 = load_scenario("sim3")->params();
  CHECK(sim3.static_friction_dry == 0.85);
  CHECK(sim3.static_friction_wet == 0.4);
  CHECK(sim3.dynamic_friction_dry == 0.35);
  CHECK(sim3.dynamic_friction_wet == 0.14);
  CHECK(load_scenario("sim1b")->until() == 300);
}

TEST_CASE("sim1b: water rises until t = 20 and no water is added after") {
  auto scenario = load_scenario("sim1b");
  Run run(std::move(scenario), small(*load_scenario("sim1b"), 10, 10));
  run.until(10);
  const double water_10 = run.sim->observables().total_water;
  run.until(19.9);
  CHECK(run.sim->observables().total_water > water_10);
  run.until(20.0 + 0.5 * run.sim->params().dt);
  const double water_20 = run.sim->observables().total_water;
  CHECK(std::get<double>(rainslide::engine::get_param(run.sim->params(), "rain_intensity")) == 0);
  run.until(60);
  CHECK(run.sim->observables().total_water == water_20);
  bool announced = false;
  for (const auto& m : run.messages) announced = announced || m == "rain stopped at t = 20.00";
  CHECK(announced);
}

TEST_CASE("sim2 (more cohesion) fails later and sim3 (less friction) sooner than sim1") {
  const double sim1 = first_trigger("sim1", 3000);
  const double sim2 = first_trigger("sim2", 6000);
  const double sim3 = first_trigger("sim3", 3000);
  REQUIRE(sim1 > 0);
  REQUIRE(sim3 > 0);
  CHECK(sim3 < sim1);
  CHECK((sim2 < 0 || sim2 > sim1));
}

TEST_CASE("trigger_vs_slope: an isolated particle triggers at Eq. 18's time within one step") {
  for (const double slope : {35.0, 40.0, 45.0, 50.0}) {
    INFO("slope " << slope);
    auto scenario = load_scenario("trigger_vs_slope");
    Params p = scenario->params();
    p.slope_angle = slope;  // as `--set slope_angle=...` does
    Run run(std::move(scenario), p);
    run.until(p.dt * 200000);
    REQUIRE(run.stopped);
    REQUIRE(run.sim->events().size() == 1);
    const double expected = eq18(slope, 0.01, 9.81, 0.01, 1.15, 0.45, 0.01);
    const double simulated = run.sim->events().front().trigger_time;
    CHECK(simulated >= expected - 1e-9);
    CHECK(simulated <= expected + p.dt + 1e-9);
    REQUIRE(!run.messages.empty());
    CHECK(run.messages.back().find("slope " + std::to_string(int(slope)) + ".0 deg") == 0);
  }
}

TEST_CASE("weak_band: the first avalanche starts inside the band of zero cohesion") {
  auto scenario = load_scenario("weak_band");
  Run run(std::move(scenario), small(*load_scenario("weak_band"), 40, 4));
  while (run.sim->events().empty() && run.sim->observables().rain_time < 1000) run.steps(1);
  REQUIRE(!run.sim->events().empty());
  const double x = run.sim->events().front().first_x;
  CHECK(x >= 20);
  CHECK(x < 30);
  int in_band = 0, unpainted = 0;
  for (int i = 0; i < run.sim->particles().size(); ++i) {
    const double px = run.sim->particles().x[i];
    if (px < 20 || px >= 30 || run.sim->particles().status[i] == rainslide::engine::ParticleStatus::kLeft)
      continue;
    ++in_band;
    if (run.sim->cohesion_at(i) != 0) ++unpainted;
  }
  CHECK(in_band > 0);
  CHECK(unpainted == 0);
}

TEST_CASE("storm_pulses: water rises in each burst and stays flat in the dry spells") {
  auto scenario = load_scenario("storm_pulses");
  Run run(std::move(scenario), small(*load_scenario("storm_pulses"), 6, 6));
  auto water_at = [&](double t) {
    run.until(t);
    return run.sim->observables().total_water;
  };
  const double w10 = water_at(10), w140 = water_at(140);
  const double w160 = water_at(160), w340 = water_at(340);
  const double w360 = water_at(360), w490 = water_at(490);
  CHECK(w140 > w10);
  CHECK(w340 == w160);
  CHECK(w490 > w360);  // the second burst runs from t = 350 to 500
}

TEST_CASE("tilt_table: the slope fails at the first degree whose tangent beats the weakest friction") {
  auto scenario = load_scenario("tilt_table");
  Run run(std::move(scenario), small(*load_scenario("tilt_table"), 10, 10));
  double weakest = 1e9;
  for (int i = 0; i < run.sim->particles().size(); ++i)
    weakest = std::min(weakest, run.sim->static_friction_at(i));
  while (run.pauses == 0 && run.sim->observables().rain_time < 200) run.steps(1);
  REQUIRE(run.pauses == 1);
  const double angle = run.sim->params().slope_angle;
  const double rad = M_PI / 180;
  CHECK(std::tan(angle * rad) > weakest);
  CHECK(std::tan((angle - 1) * rad) <= weakest);
  REQUIRE(run.messages.size() >= 2);
  CHECK(run.messages[0].rfind("the slope failed at ", 0) == 0);
}
