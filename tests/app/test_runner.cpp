// The runner: run folders, script failures keep what was computed, frames round-trip.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "app/headless.hpp"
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
  CHECK(app::exit_code_for(runner.status()) == 3);  // headless: the first error ends the run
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

namespace {

// Every line of the runner's log, oldest kept first.
std::string log_text(const app::Runner& runner) {
  std::string out;
  for (std::size_t k = runner.log().first(); k < runner.log().end(); ++k)
    out += runner.log().at(k).text + "\n";
  return out;
}

}  // namespace

TEST_CASE("with script_errors_pause a failing callback pauses the run, which then completes") {
  const auto dir = fresh_dir("pause_on_error");
  const auto script = dir / "broken.lua";
  write_file(script,
             "scenario { name = \"broken\", horizon = 3 }\n"
             "at(1, function()\n"
             "  local x = nil\n"
             "  return x.field\n"
             "end)\n"
             "every(0.5, function() say('tick %g', clock.rain) end)\n");
  app::RunOptions o = small_run(script.string(), dir / "out");
  o.script_errors_pause = true;
  app::Runner runner(o);
  std::vector<double> paused_at;
  while (runner.step()) {
    const app::PauseRequest request = runner.take_pause_request();
    if (request == app::PauseRequest::kScriptError)
      paused_at.push_back(runner.simulation().observables().rain_time);
  }
  REQUIRE(paused_at.size() == 1);  // once: the callback is disabled
  CHECK(paused_at[0] == Approx(1));
  CHECK(runner.status() == app::RunStatus::kCompleted);
  CHECK(runner.script_errors() == 1);
  const std::string log = log_text(runner);
  CHECK_THAT(log, Contains("broken.lua:4: attempt to index a nil value") &&
                      Contains("tick 1\n") && Contains("tick 3"));  // the rest went on, at t = 1 too
  // run.json: completed, with the error on record.
  CHECK_THAT(read(dir / "out" / "run.json"),
             Contains("\"status\": \"completed\"") && Contains("1 script error") &&
                 Contains("broken.lua:4:"));
  // log.txt has every line, the levels named.
  CHECK_THAT(read(dir / "out" / "log.txt"),
             Contains("broken.lua:4: attempt to index") && Contains("script: tick 1.5") &&
                 Contains("warning: paused"));
}

TEST_CASE("a ':' line error is logged with a pause request and the run goes on") {
  app::RunOptions o = small_run("sim1", fresh_dir("console_error"));
  o.script_errors_pause = true;
  o.until = 1;
  app::Runner runner(o);
  runner.step();
  runner.run_lua("when(function() return state.movng > 25 end, function() pause() end)");
  CHECK(runner.take_pause_request() == app::PauseRequest::kNone);  // registered, not run yet
  CHECK(runner.step());
  CHECK(runner.take_pause_request() == app::PauseRequest::kScriptError);
  CHECK(runner.status() == app::RunStatus::kRunning);
  runner.run_lua("callbacks()");
  CHECK_THAT(runner.log().back().text, Contains("(console):1") && Contains("disabled"));
  runner.run_lua("nil + 1");
  CHECK(runner.take_pause_request() == app::PauseRequest::kScriptError);
  while (runner.step()) {
  }
  CHECK(runner.status() == app::RunStatus::kCompleted);
}

TEST_CASE("a reload's check names the syntax error and leaves nothing behind") {
  const auto dir = fresh_dir("check");
  const auto script = dir / "lesson.lua";
  write_file(script, "scenario { name = \"x\" }\nat(10, function() rain(0) )\n");
  app::RunOptions o = small_run(script.string(), dir / "out");
  CHECK_THROWS_WITH(app::Runner::check(o), Contains("lesson.lua:2:"));
  CHECK_FALSE(std::filesystem::exists(dir / "out"));  // no output folder was opened
  write_file(script, "scenario { name = \"x\" }\nat(10, function() rain(0) end)\n");
  CHECK_NOTHROW(app::Runner::check(o));
}

TEST_CASE("a reader following the log by sequence number sees every line after a trim") {
  app::RunOptions o = small_run("sim1", fresh_dir("log_trim"));
  o.out_dir.clear();
  app::Runner runner(o);
  std::size_t next = 0;  // what the view keeps: the next line's sequence number
  std::vector<long> seen;
  auto follow = [&] {
    const tui::LogBuffer& log = runner.log();
    REQUIRE(next >= log.first());  // read often enough: nothing was dropped unread
    for (; next < log.end(); ++next) {
      const std::string& text = log.at(next).text;
      if (text.rfind("n ", 0) == 0) seen.push_back(std::stol(text.substr(2)));
    }
  };
  // 1000 messages per ':' line (the cap per call); 120 lines run the log past its 100000.
  for (int chunk = 0; chunk < 120; ++chunk) {
    runner.run_lua("for i = 1, 1000 do say('n %d', " + std::to_string(chunk * 1000) + " + i) end");
    follow();
  }
  CHECK(runner.log().first() > 0);  // lines were dropped
  CHECK(runner.log().size() <= 100000);
  REQUIRE(seen.size() == 120000);
  for (std::size_t k = 0; k < seen.size(); ++k)
    if (seen[k] != static_cast<long>(k) + 1) FAIL("line " << k << " reads " << seen[k]);
}

TEST_CASE("plot notes go to log.txt as details; the screen gets one line") {
  const auto dir = fresh_dir("export_notes");
  app::RunOptions o = small_run("sim1", dir);
  o.until = 1;
  app::Runner runner(o);
  while (runner.step()) {
  }
  const std::string summary = runner.export_now();
  CHECK(summary.find('\n') == std::string::npos);
  std::size_t details = 0;
  for (std::size_t k = runner.log().first(); k < runner.log().end(); ++k)
    details += runner.log().at(k).kind == app::LogLine::Kind::kDetail;
  if (details > 0) CHECK_THAT(summary, Contains(" notes in ") || Contains(" note in "));
  CHECK_THAT(summary, Contains("plots: ") || Contains("export failed"));
  const std::string file = read(dir / "log.txt");
  CHECK(static_cast<std::size_t>(std::count(file.begin(), file.end(), '\n')) >= details);
  if (details > 0) CHECK_THAT(file, Contains("detail: plot note: "));
}
