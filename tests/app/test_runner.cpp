// The runner: run folders, script failures keep what was computed, frames round-trip.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "app/runner.hpp"
#include "export/xyz.hpp"
#include "script/scenario.hpp"

using namespace rainslide;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("rainslide_test_runner_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

app::RunOptions small_run(const std::string& scenario, const std::filesystem::path& out) {
  app::RunOptions o;
  o.scenario = scenario;
  o.out_dir = out;
  o.lua_dir = std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
  o.overrides = {{"grid_nx", "8"}, {"grid_ny", "8"}, {"slope_length", "20"}, {"slope_width", "8"}};
  return o;
}

void write_file(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

}  // namespace

TEST_CASE("a headless run writes every file of the run folder") {
  const auto dir = fresh_dir("folder");
  app::RunOptions o = small_run("sim1", dir);
  o.until = 2;
  o.quiet_stride = 1;
  {
    app::Runner runner(o);
    while (runner.step()) {
    }
    CHECK(runner.status() == app::RunStatus::kCompleted);
    CHECK(runner.simulation().observables().rain_time == Approx(2));
  }
  const std::string timeseries = read(dir / "timeseries.csv");
  CHECK(timeseries.rfind("step,rain_time,dynamics_time,kinetic_energy,", 0) == 0);
  CHECK(lines(timeseries) == 1 + 201);  // header, the initial row and one per step (stride 1)
  CHECK(read(dir / "events.csv").rfind("id,trigger_time,", 0) == 0);
  CHECK(read(dir / "triggers.csv").rfind("rain_time,dynamics_time,particle,", 0) == 0);
  const std::string particles = read(dir / "particles.csv");
  CHECK(lines(particles) == 1 + 64);
  const std::string json = read(dir / "run.json");
  CHECK_THAT(json, Contains("\"status\": \"completed\"") && Contains("\"seed\": 1") &&
                       Contains("\"slope_angle\"") && Contains("\"version\""));
}

TEST_CASE("the same scenario and seed give byte-identical outputs through the runner") {
  auto run = [](const std::string& name, std::uint64_t seed) {
    const auto dir = fresh_dir(name);
    app::RunOptions o = small_run("sim1", dir);
    // Steep and fast: motion within the horizon (the pore pressure follows the water at once).
    for (auto kv : {std::pair{"rain_rate", "0.5"}, {"slope_angle", "36"}, {"friction_spread", "0.1"},
                    {"infiltration_lag", "0"}, {"lubrication_rate", "0.05"}})
      o.overrides.emplace_back(kv.first, kv.second);
    o.until = 30;
    o.seed = seed;
    app::Runner runner(o);
    while (runner.step()) {
    }
    REQUIRE(runner.simulation().events().size() > 0);
    return read(dir / "timeseries.csv") + read(dir / "events.csv") + read(dir / "particles.csv");
  };
  const std::string a = run("same_a", 5), b = run("same_b", 5), c = run("same_c", 6);
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE("a script error ends the run with its message and keeps what was computed") {
  const auto dir = fresh_dir("script_error");
  const auto script = dir / "broken.lua";
  write_file(script,
             "scenario { name = \"broken\", horizon = 50 }\n"
             "at(1, function()\n"
             "  local x = nil\n"
             "  return x.field\n"
             "end)\n");
  app::RunOptions o = small_run(script.string(), dir / "out");
  app::Runner runner(o);
  int steps = 0;
  while (runner.step()) ++steps;
  CHECK(runner.status() == app::RunStatus::kScriptError);
  CHECK(steps == 99);  // the callback fails after the step that reaches t = 1
  REQUIRE(!runner.log().empty());
  CHECK_THAT(runner.log().at(runner.log().first()).text, Contains("broken.lua:4:"));
  CHECK(lines(read(dir / "out" / "timeseries.csv")) > 1);
  CHECK_THAT(read(dir / "out" / "run.json"),
             Contains("\"status\": \"script_error\"") && Contains("broken.lua:4:"));
}

TEST_CASE("a syntax error is reported with file and line before anything runs") {
  const auto dir = fresh_dir("syntax");
  const auto script = dir / "syntax.lua";
  write_file(script, "scenario { name = \"x\" }\nset { slope_angle = }\n");
  CHECK_THROWS_WITH(app::Runner(small_run(script.string(), dir / "out")), Contains("syntax.lua:2:"));
}

TEST_CASE("bad parameters and unwritable folders are named") {
  app::RunOptions o = small_run("sim1", fresh_dir("bad_param"));
  o.overrides.emplace_back("mass", "-1");
  CHECK_THROWS_WITH(app::Runner(o), Contains("parameter mass"));
  o = small_run("sim1", "/proc/rainslide_cannot_write_here");
  CHECK_THROWS_WITH(app::Runner(o), Contains("/proc/rainslide_cannot_write_here"));
  CHECK_THROWS_WITH(app::Runner(small_run("sim7", fresh_dir("bad_preset"))), Contains("sim1b"));
}

TEST_CASE("the sim1b preset stops the rain at t = 20") {
  app::RunOptions o = small_run("sim1b", fresh_dir("sim1b"));
  o.until = 25;
  app::Runner runner(o);
  double water_at_20 = -1;
  while (runner.step()) {
    const auto& obs = runner.simulation().observables();
    if (obs.rain_time >= 20 - 1e-9 && water_at_20 < 0) water_at_20 = obs.total_water;
  }
  REQUIRE(water_at_20 > 0);
  // No more rain: the soil drains (k_d = 1e-3 per second over the last 5 s).
  const double drained = water_at_20 * std::exp(-runner.simulation().params().drainage_rate * 5);
  CHECK(runner.simulation().observables().total_water == Approx(drained).epsilon(1e-9));
  CHECK(runner.simulation().params().rain_intensity == 0);
}

TEST_CASE("frames written as extended XYZ start a new run where the old one was") {
  const auto dir = fresh_dir("frames");
  app::RunOptions o = small_run("sim1", dir);
  o.overrides.emplace_back("rain_rate", "0.5");
  o.overrides.emplace_back("slope_angle", "45");
  o.frame_interval = 5;
  o.until = 20;
  engine::Particles last;
  {
    app::Runner runner(o);
    while (runner.step()) {
    }
    last = runner.simulation().particles();
  }
  const std::string frames = read(dir / "frames.xyz");
  CHECK_THAT(frames, Contains("Properties=species:S:1:id:I:1:pos:R:3:velo:R:3"));
  const engine::Particles back = exporter::read_last_xyz_frame(dir / "frames.xyz", 1e-4);
  int on_slope = 0;
  for (int i = 0; i < last.size(); ++i) on_slope += last.status[i] != engine::ParticleStatus::kLeft;
  REQUIRE(back.size() == on_slope);
  // The last frame is at t = 20, the end of the run: same positions and water, bit for bit.
  for (int i = 0, k = 0; i < last.size(); ++i) {
    if (last.status[i] == engine::ParticleStatus::kLeft) continue;
    CHECK(back.x[k] == last.x[i]);
    CHECK(back.water[k] == last.water[i]);
    ++k;
  }
  app::RunOptions again = small_run("sim1", fresh_dir("frames_again"));
  again.initial_frames = dir / "frames.xyz";
  again.until = 1;
  app::Runner restarted(again);
  CHECK(restarted.simulation().particles().size() == on_slope);
}
