// Sessions that replay (session.lua) and snapshot files (save and resume): a replayed or resumed
// run writes the same data files, byte for byte, as the run it recorded.
#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

#include "app/app_test_support.hpp"
#include "app/runner.hpp"
#include "app/session.hpp"
#include "app/snapshot.hpp"
#include "app/snapshot_file.hpp"

using namespace rainslide;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path fresh_dir(const std::string& name) { return testing::fresh_dir("session", name); }
using testing::read_file;

void require_same_data(const std::filesystem::path& a, const std::filesystem::path& b) {
  testing::require_same_data(a, b, {"timeseries.csv", "events.csv", "triggers.csv", "particles.csv", "frames.xyz"});
  CHECK(testing::run_json_without_wall_time(a) == testing::run_json_without_wall_time(b));
}

// Lua state that decides the run: a counter, math.random, a lesson part-way through, a branch.
constexpr const char* kScenario = R"(scenario { name = "session", preset = "sim1", horizon = 20 }
local ticks = 0
every(0.5, function()
  ticks = ticks + 1
  if ticks % 7 == 0 then rain(0.5 + math.random()) end
end)
lesson(function()
  wait(3)
  set { lubrication_rate = 0.08 }
  wait_event("end")
  rain(2)
end)
at(6, function()
  if branch(function() rain(0) end, "rain stops") then say("branch side: rain stopped") end
end)
)";

std::filesystem::path write_scenario(const std::filesystem::path& dir) {
  const auto file = dir / "session_test.lua";
  std::ofstream(file) << kScenario;
  return file;
}

app::RunOptions options(const std::filesystem::path& scenario, const std::filesystem::path& out) {
  app::RunOptions o = testing::small_slope_options(scenario, out);
  o.quiet_stride = 3;
  o.frame_interval = 2;
  o.event_frame_interval = 0.3;
  return o;
}

// Steps to the end; before each step, outside(runner, step).
void run_out(app::Runner& runner, const std::function<void(app::Runner&, std::int64_t)>& outside = {}) {
  do {
    if (outside) outside(runner, runner.simulation().observables().step);
  } while (runner.step());
  REQUIRE(runner.status() == app::RunStatus::kCompleted);
}

// The friction field times 0.97 (a painted field for the journal).
engine::PaintSurface painted(const app::Runner& runner) {
  engine::PaintSurface p{engine::SurfaceField::kFrictionFactor, runner.simulation().surface().friction_factor};
  p.values *= 0.97;
  return p;
}

// What the instructor does after the rewind, at fixed steps.
void after_rewind(app::Runner& r, std::int64_t step) {
  if (step == 800) r.run_lua("rain(0.3)");
  if (step == 900) r.apply(engine::SetParam{"slope_angle", 34.25});
  if (step == 950) r.apply(painted(r));
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("session.lua of a run with a rewind in the middle replays to the same files byte for byte") {
  const auto dir = fresh_dir("rewind");
  const auto script = write_scenario(dir);
  std::unique_ptr<app::Runner> restored;
  {
    app::Runner original(options(script, dir / "run"));
    std::optional<app::RunSnapshot> at500;
    run_out(original, [&](app::Runner& r, std::int64_t step) {
      if (step == 150) r.run_lua("set { slope_angle = 34.5 }");
      if (step == 300) r.apply(engine::SetRainIntensity{1.5});
      if (step == 500) at500 = r.snapshot("T");
      if (step == 600) r.apply(engine::SetRainIntensity{0.2});  // undone by the rewind
      if (step == 700 && !restored) restored = r.restore(*at500);
    });
  }
  REQUIRE(restored);
  run_out(*restored, after_rewind);
  REQUIRE(restored->journal().size() == 5);
  const auto folder = restored->options().out_dir;
  restored.reset();
  REQUIRE(folder == dir / "run.2");

  // The same history applied straight, without a rewind: the truth the session must reach.
  {
    app::Runner straight(options(script, dir / "straight"));
    run_out(straight, [](app::Runner& r, std::int64_t step) {
      if (step == 150) r.run_lua("set { slope_angle = 34.5 }");
      if (step == 300) r.apply(engine::SetRainIntensity{1.5});
      after_rewind(r, step);
    });
  }
  require_same_data(dir / "straight", folder);

  // `rainslide run run.2/session.lua`: only the session file, no options of its own.
  app::RunOptions replay;
  replay.scenario = (folder / "session.lua").string();
  replay.out_dir = dir / "replay";
  replay.lua_dir = std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
  {
    app::Runner replayed(replay);
    CHECK(replayed.options().scenario == script.string());  // the run it recorded
    CHECK(replayed.options().journal.size() == 5);
    run_out(replayed);
    CHECK(replayed.journal().size() == 5);
  }
  require_same_data(folder, dir / "replay");
  // A replay records itself alike: its session.lua is the recorded one.
  CHECK(read_file(dir / "replay" / "session.lua") == read_file(folder / "session.lua"));
  // The rewound-away command of step 600 changed the first run (so dropping it was tested).
  CHECK(read_file(dir / "run" / "timeseries.csv") != read_file(folder / "timeseries.csv"));
}

TEST_CASE("a lane that is the branch side of branch() replays as that lane") {
  const auto dir = fresh_dir("branch");
  const auto script = write_scenario(dir);
  {
    app::Runner main(options(script, dir / "main"));
    run_out(main);
  }
  {
    app::Runner lane(options(script, dir / "lane"));
    run_out(lane, [](app::Runner& r, std::int64_t step) {
      if (step == 100) r.take_branch_side(1);
    });
  }
  CHECK_THAT(read_file(dir / "lane" / "session.lua"), Contains("{step = 100, branch_side = 1}"));
  app::RunOptions replay;
  replay.scenario = (dir / "lane" / "session.lua").string();
  replay.out_dir = dir / "replay";
  replay.lua_dir = std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
  {
    app::Runner replayed(replay);
    run_out(replayed);
  }
  require_same_data(dir / "lane", dir / "replay");
  CHECK_THAT(read_file(dir / "replay" / "log.txt"), Contains("branch side: rain stopped"));
  // fn ran in the lane and not in the main run, which went on otherwise.
  CHECK(read_file(dir / "main" / "timeseries.csv") != read_file(dir / "lane" / "timeseries.csv"));
  CHECK_THAT(read_file(dir / "main" / "log.txt"), !Contains("branch side"));
}

TEST_CASE("session.lua reads back every journal entry bit for bit and byte for byte") {
  const auto dir = fresh_dir("lossless");
  const auto script = write_scenario(dir);
  app::Runner run(options(script, dir / "run"));
  REQUIRE(run.step());
  const std::vector<std::string> lines = {"rain(0.1)", "say(\"]]=]==]\")", "say('a\\r') --\r\n",
                                          "\n-- a line that starts with a newline", "x = \"\\0\""};
  for (const auto& line : lines) run.run_lua(line);
  run.apply(engine::SetRainIntensity{0.1 + 0.2});
  run.apply(engine::SetParam{"slope_angle", 1.0 / 3.0 + 34});
  run.apply(engine::SetParam{"effective_stress", true});
  run.apply(engine::SetParam{"no_such_parameter", std::string("a \"name\"")});  // rejected, kept
  engine::PaintSurface paint = painted(run);
  paint.values(0, 0) = -0.0;
  paint.values(1, 0) = 1e-300;
  paint.values(0, 1) = 0.1;
  run.apply(paint);
  run.take_branch_side(3);
  run.finish(app::RunStatus::kCompleted);

  app::RunOptions replay;
  replay.scenario = (dir / "run" / "session.lua").string();
  const app::RunOptions o = app::open_session(replay);
  REQUIRE(o.scenario_source);
  CHECK(*o.scenario_source == kScenario);
  CHECK(o.overrides == options(script, "").overrides);
  CHECK(o.quiet_stride == 3);
  CHECK(o.frame_interval == 2);
  CHECK(o.event_frame_interval == 0.3);
  const app::Journal& want = run.journal();
  REQUIRE(o.journal.size() == want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    INFO("entry " << k);
    CHECK(o.journal[k].step == want[k].step);
    REQUIRE(o.journal[k].what.index() == want[k].what.index());
    if (const auto* line = std::get_if<app::LuaLine>(&want[k].what))
      CHECK(std::get<app::LuaLine>(o.journal[k].what).code == line->code);
    if (const auto* side = std::get_if<app::BranchSide>(&want[k].what))
      CHECK(std::get<app::BranchSide>(o.journal[k].what).ordinal == side->ordinal);
    const auto* command = std::get_if<engine::Command>(&want[k].what);
    if (!command) continue;
    const auto& got = std::get<engine::Command>(o.journal[k].what);
    REQUIRE(got.index() == command->index());
    if (const auto* rain = std::get_if<engine::SetRainIntensity>(command))
      CHECK(same_bits(std::get<engine::SetRainIntensity>(got).intensity, rain->intensity));
    if (const auto* set = std::get_if<engine::SetParam>(command)) {
      const auto& s = std::get<engine::SetParam>(got);
      CHECK(s.name == set->name);
      REQUIRE(s.value.index() == set->value.index());
      if (const auto* r = std::get_if<engine::Real>(&set->value))
        CHECK(same_bits(std::get<engine::Real>(s.value), *r));
      else
        CHECK(s.value == set->value);
    }
    if (const auto* p = std::get_if<engine::PaintSurface>(command)) {
      const auto& q = std::get<engine::PaintSurface>(got);
      CHECK(q.field == p->field);
      REQUIRE(q.values.rows() == p->values.rows());
      REQUIRE(q.values.cols() == p->values.cols());
      CHECK(std::memcmp(q.values.data(), p->values.data(),
                        static_cast<std::size_t>(p->values.size()) * sizeof(double)) == 0);
    }
  }
}

TEST_CASE("session{} errors name the entry and the rule") {
  const auto dir = fresh_dir("errors");
  const auto expect_error = [&](const std::string& text, const std::string& message) {
    std::ofstream(dir / "s.lua") << text;
    app::RunOptions o;
    o.scenario = (dir / "s.lua").string();
    INFO(text);
    CHECK_THROWS_WITH(app::open_session(o), Contains(message));
  };
  expect_error("session { scenario = 'sim1', journal = { {step = 3} } }",
               "session{}.journal[1]: give exactly one of lua, rain, set, paint, branch_side");
  expect_error("session { scenario = 'sim1', journal = { {step = -1, rain = 0} } }",
               "session{}.journal[1].step must be a whole number >= 0");
  expect_error("session { scenario = 'sim1', journal = { {step = 5, rain = 0}, {step = 4, rain = 1} } }",
               "steps must not decrease");
  expect_error("session { scenario = 'sim1', format = 2 }", "format 2: this rainslide reads format 1");
  expect_error("session { scenario = 'sim1', colour = 1 }", "unknown key 'colour'");
  expect_error("session { scenario = 'sim1', journal = { {step = 1, paint = 'cohesion', rows = 1e12, "
               "cols = 1e12, values = {}} } }",
               "rows and cols must be at most 16777216");
  expect_error("session { scenario = 'sim1', journal = { {step = 2.5, rain = 0} } }",
               "step must be a whole number >= 0");
  expect_error("set { slope_angle = 30 }\nsession { scenario = 'sim1' }", "stands alone");
  expect_error("session { scenario = 'sim1' }\nat(1, function() end)", "stands alone");
  // A whole number written as a float is a step all the same.
  std::ofstream(dir / "s.lua") << "session { scenario = 'sim1', journal = { {step = 1e3, rain = 0} } }";
  app::RunOptions o;
  o.scenario = (dir / "s.lua").string();
  const app::RunOptions opened = app::open_session(o);
  REQUIRE(opened.journal.size() == 1);
  CHECK(opened.journal[0].step == 1000);
  CHECK(opened.scenario == "sim1");
  CHECK(!opened.scenario_source);
}

TEST_CASE("save at a step, resume: the resumed folder is byte-identical to the uninterrupted run") {
  const auto dir = fresh_dir("resume");
  const auto script = write_scenario(dir);
  const auto file = dir / "lesson.snapshot";
  {
    app::Runner run(options(script, dir / "run"));
    run_out(run, [&](app::Runner& r, std::int64_t step) {
      if (step == 150) r.run_lua("set { slope_angle = 34.5 }");
      if (step == 300) r.apply(engine::SetRainIntensity{1.5});
      if (step == 700) app::save_snapshot_file(file, r);  // and the run goes on
    });
  }
  app::RunOptions o;
  o.out_dir = dir / "resumed";
  o.lua_dir = std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
  std::vector<std::int64_t> done;
  auto resumed = app::resume(file, o, [&](std::int64_t d, std::int64_t total) {
    CHECK(total == 700);
    done.push_back(d);
  });
  CHECK(resumed->simulation().observables().step == 700);
  REQUIRE(!done.empty());
  CHECK(done.back() == 700);
  run_out(*resumed);
  resumed.reset();
  require_same_data(dir / "run", dir / "resumed");
}

TEST_CASE("a snapshot file that is truncated, changed, of another format or not one is a clear error") {
  const auto dir = fresh_dir("checks");
  const auto script = write_scenario(dir);
  app::Runner run(options(script, dir / "run"));
  for (int s = 0; s < 50; ++s) REQUIRE(run.step());
  run.apply(engine::SetRainIntensity{0.7});
  const app::SnapshotFile saved = app::snapshot_file(run);
  const std::string bytes = app::encode(saved);
  const app::SnapshotFile back = app::decode(bytes, "x.snapshot");
  CHECK(back.step == 50);
  CHECK(back.digest == app::state_digest(run.simulation()));
  CHECK(back.session == saved.session);
  CHECK(back.app_version == saved.app_version);

  const auto fails = [](const std::string& b, const std::string& message) {
    CHECK_THROWS_AS(app::decode(b, "x.snapshot"), app::SnapshotFileError);
    CHECK_THROWS_WITH(app::decode(b, "x.snapshot"), Contains("x.snapshot: " + message));
  };
  for (const std::size_t keep : {std::size_t{0}, std::size_t{7}, std::size_t{30}, bytes.size() / 2, bytes.size() - 1})
    fails(bytes.substr(0, keep), "truncated");
  std::string changed = bytes;
  changed[changed.size() - 20] ^= 0x01;
  fails(changed, "the checksum does not match");
  std::string other = bytes;
  other.replace(other.find("format 1"), 8, "format 2");
  fails(other, "snapshot format 2: this rainslide reads format 1");
  fails("-- a Lua file\n", "not a rainslide snapshot file");

  // A file whose checksum holds but whose session does not reach the saved state.
  app::SnapshotFile forged = saved;
  forged.session.replace(forged.session.find("rain = 0.7"), 10, "rain = 0.8");
  std::ofstream(dir / "forged.snapshot", std::ios::binary) << app::encode(forged);
  app::RunOptions o;
  o.lua_dir = std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
  o.out_dir = dir / "forged";
  CHECK_THROWS_WITH(app::resume(dir / "forged.snapshot", o),
                    Contains("does not reproduce the saved state") && Contains("forged.snapshot"));
}

TEST_CASE("the state digest follows what first_difference compares") {
  const auto dir = fresh_dir("digest");
  const auto script = write_scenario(dir);
  app::Runner a(options(script, "")), b(options(script, ""));
  for (int s = 0; s < 20; ++s) {
    REQUIRE(a.step());
    REQUIRE(b.step());
  }
  CHECK(app::first_difference(a.simulation(), b.simulation()).empty());
  CHECK(app::state_digest(a.simulation()) == app::state_digest(b.simulation()));
  b.apply(engine::SetParam{"slope_angle", 34.0000001});  // a parameter only
  CHECK(app::first_difference(a.simulation(), b.simulation()) == "parameter slope_angle");
  CHECK(app::state_digest(a.simulation()) != app::state_digest(b.simulation()));
  REQUIRE(a.step());  // a step on: the particles and clocks move
  CHECK(app::state_digest(a.simulation()) != app::state_digest(b.simulation()));
}

TEST_CASE("the session{} example of docs/lua-api.md replays as its text says") {
  std::ifstream doc(std::string(RAINSLIDE_SOURCE_DIR) + "/docs/lua-api.md");
  std::string line, example;
  bool inside = false, found = false;
  while (std::getline(doc, line) && !found) {
    if (line == "```lua") {
      inside = true;
      example.clear();
    } else if (inside && line == "```") {
      inside = false;
      found = example.rfind("session {", 0) == 0;
    } else if (inside) {
      example += line + "\n";
    }
  }
  REQUIRE(found);
  const auto dir = fresh_dir("docs");
  std::ofstream(dir / "session.lua") << example;
  app::RunOptions o;
  o.scenario = (dir / "session.lua").string();
  o.out_dir = dir / "replay";
  o.lua_dir = std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
  app::Runner run(o);
  CHECK(run.simulation().particles().size() == 100);  // the 10 x 10 grid
  CHECK(run.until() == 20);
  const double rain_before = run.simulation().params().rain_intensity;
  CHECK(rain_before > 0);
  run_out(run, [&](app::Runner& r, std::int64_t step) {
    const double rain = r.simulation().params().rain_intensity;
    if (step == 500) CHECK(rain == rain_before);  // before the entry of step 500
    if (step == 501 || step == 900) CHECK(rain == 0);
    if (step == 901) CHECK(rain == 2);
  });
  CHECK(run.simulation().params().rain_intensity == 2);
  REQUIRE(run.journal().size() == 2);
  CHECK(run.journal()[0].step == 500);
  CHECK(run.journal()[1].step == 900);
  bool said = false;
  for (std::size_t k = run.log().first(); k < run.log().end(); ++k)
    said = said || run.log().at(k).text.find("the rain stops") != std::string::npos;
  CHECK(said);
}

TEST_CASE("a live view's run that went on past a failing callback replays past it headless") {
  const auto dir = fresh_dir("errors_pause");
  const auto script = dir / "fails.lua";
  std::ofstream(script) << kScenario << "at(3, function() error(\"boom\") end)\n";
  app::RunOptions live = options(script, dir / "live");
  live.script_errors_pause = true;  // as the live view runs
  {
    app::Runner run(live);
    run_out(run, [](app::Runner& r, std::int64_t step) {
      if (step == 400) r.apply(engine::SetRainIntensity{1.2});
    });
    CHECK(run.script_errors() == 1);
  }
  CHECK_THAT(read_file(dir / "live" / "session.lua"), Contains("script_errors = \"pause\""));
  app::RunOptions replay;  // headless: the first error would end the run
  replay.scenario = (dir / "live" / "session.lua").string();
  replay.out_dir = dir / "replay";
  replay.lua_dir = std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
  {
    app::Runner replayed(replay);
    run_out(replayed);  // completed, past the error
    CHECK(replayed.script_errors() == 1);
  }
  require_same_data(dir / "live", dir / "replay");
}
