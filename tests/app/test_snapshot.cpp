// Run-level rewind: a restored run (a fresh run that replays the journal) writes the same files,
// byte for byte, as a run that was never interrupted.
#include <catch2/catch.hpp>
#include <fstream>
#include <functional>
#include <sstream>

#include "app/app_test_support.hpp"
#include "app/runner.hpp"
#include "app/snapshot.hpp"

using namespace rainslide;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path fresh_dir(const std::string& name) { return testing::fresh_dir("snapshot", name); }
using testing::read_file;

void require_same_folders(const std::filesystem::path& a, const std::filesystem::path& b) {
  testing::require_same_data(a, b);
  CHECK(testing::run_json_without_wall_time(a) == testing::run_json_without_wall_time(b));
}

// Lua state that decides the run: a counter, math.random, a lesson coroutine part-way through,
// and a pause request at every event start.
constexpr const char* kScenario = R"(scenario { name = "rewind", preset = "sim1", horizon = 30 }
local ticks = 0
every(0.5, function()
  ticks = ticks + 1
  if ticks % 7 == 0 then rain(0.5 + math.random()) end
end)
on_event("start", function(ev) say("event %d", ev.id); pause() end)
lesson(function()
  wait(3)
  set { lubrication_rate = 0.08 }
  wait_event("end")
  rain(2)
  say("lesson: rain 2 after the first event")
  wait_until(8)  -- still waiting here when the snapshot is taken
  set { lubrication_rate = 0.05 }
  say("lesson: done")
end)
)";

app::RunOptions options(const std::filesystem::path& script, const std::filesystem::path& out) {
  return testing::small_slope_options(script, out);
}

std::filesystem::path write_scenario(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const auto file = dir / "rewind.lua";
  std::ofstream(file) << kScenario;
  return file;
}

// What comes from outside, at fixed steps: a ':' line, then a UI command.
void outside(app::Runner& runner) {
  const auto step = runner.simulation().observables().step;
  if (step == 150) runner.run_lua("set { slope_angle = 34.5 }");
  if (step == 300) runner.apply(engine::SetRainIntensity{1.5});
}

// Steps to the end; before each step, outside() and then extra().
void run_out(app::Runner& runner, const std::function<void(app::Runner&)>& extra = {}) {
  do {
    outside(runner);
    if (extra) extra(runner);
  } while (runner.step());
  REQUIRE(runner.status() == app::RunStatus::kCompleted);
}

}  // namespace

TEST_CASE("a restored run writes byte-identical files to an uninterrupted one; the later journal is dropped") {
  const auto dir = fresh_dir("restore");
  const auto script = write_scenario(dir);
  {
    app::Runner reference(options(script, dir / "reference"));
    run_out(reference);
    REQUIRE(reference.simulation().events().size() >= 2);  // events before and after T
  }
  std::optional<app::RunSnapshot> snapshot;
  std::unique_ptr<app::Runner> restored;
  {
    app::Runner original(options(script, dir / "run"));
    run_out(original, [&](app::Runner& r) {
      const auto step = r.simulation().observables().step;
      if (step == 500) snapshot = r.snapshot("T");
      if (step == 600) r.apply(engine::SetRainIntensity{0.2});  // after T: the rewritten future
    });
    REQUIRE(snapshot);
    CHECK(snapshot->step == 500);
    CHECK(snapshot->journal.size() == 2);
    CHECK(original.journal().size() == 3);
    REQUIRE(original.simulation().events().size() >= 1);
    CHECK(snapshot->simulation->events().size() < original.simulation().events().size());
    std::vector<std::pair<std::int64_t, std::int64_t>> progress;
    restored = original.restore(*snapshot, [&](std::int64_t done, std::int64_t total) {
      progress.emplace_back(done, total);
    });
    REQUIRE(!progress.empty());
    CHECK(progress.back() == std::pair<std::int64_t, std::int64_t>{500, 500});
    for (std::size_t k = 1; k < progress.size(); ++k) CHECK(progress[k].first > progress[k - 1].first);
  }
  // The replay was quiet: its lines are details (log.txt), its pause requests dropped.
  CHECK(restored->options().out_dir == dir / "run.2");
  CHECK(restored->simulation().observables().step == 500);
  CHECK(restored->journal().size() == 2);
  CHECK(restored->take_pause_request() == app::PauseRequest::kNone);
  for (std::size_t k = restored->log().first(); k < restored->log().end(); ++k)
    CHECK(restored->log().at(k).kind == tui::LogEntry::Kind::kDetail);
  run_out(*restored);
  restored.reset();
  require_same_folders(dir / "reference", dir / "run.2");
  // The command after T changed the original's future (so dropping it was a real test).
  CHECK(read_file(dir / "run" / "timeseries.csv") != read_file(dir / "reference" / "timeseries.csv"));
  CHECK_THAT(read_file(dir / "run.2" / "log.txt"), Contains("(replay) event 1"));
}

TEST_CASE("a snapshot at step 0 restores to a run that goes on like any other") {
  const auto dir = fresh_dir("step0");
  const auto script = write_scenario(dir);
  {
    app::Runner reference(options(script, dir / "reference"));
    run_out(reference);
  }
  app::Runner original(options(script, dir / "run"));
  const app::RunSnapshot start = original.snapshot("start");
  for (int s = 0; s < 700; ++s) {
    outside(original);
    REQUIRE(original.step());
  }
  auto restored = original.restore(start);
  CHECK(restored->simulation().observables().step == 0);
  CHECK(restored->journal().empty());
  run_out(*restored);
  restored.reset();
  require_same_folders(dir / "reference", dir / "run.2");
}

TEST_CASE("restore steps on to a target after the check, writes a new folder each time, and names a mismatch") {
  const auto dir = fresh_dir("target");
  const auto script = write_scenario(dir);
  app::Runner original(options(script, dir / "run"));
  for (int s = 0; s < 400; ++s) {
    outside(original);
    REQUIRE(original.step());
  }
  const app::RunSnapshot at400 = original.snapshot();
  auto on = original.restore(at400, {}, 450);
  CHECK(on->simulation().observables().step == 450);
  CHECK(on->options().out_dir == dir / "run.2");
  auto again = on->restore(at400);  // from run.2: the next free number, not run.2.2
  CHECK(again->options().out_dir == dir / "run.3");
  // A journal that lost the ':' line at step 300: the replay cannot reach the copy.
  app::RunSnapshot broken = at400;
  broken.journal.clear();
  try {
    (void)original.restore(broken);
    FAIL("restore accepted a replay that differs from the snapshot");
  } catch (const std::logic_error& error) {
    CHECK_THAT(error.what(), Contains("differs from the snapshot") && Contains("step 400"));
  }
}

TEST_CASE("bookmarks from Lua and restore requests") {
  const auto dir = fresh_dir("bookmarks");
  const auto script = write_scenario(dir);
  app::Runner runner(options(script, {}));
  for (int s = 0; s < 100; ++s) REQUIRE(runner.step());
  runner.run_lua("snapshot('b1')");
  REQUIRE(runner.find_bookmark("b1") != nullptr);
  CHECK(runner.find_bookmark("b1")->step == 100);
  runner.run_lua("n = #bookmarks()");
  runner.run_lua("restore('b1')");
  // Headless: refused with a warning, the run goes on.
  CHECK_FALSE(runner.take_restore_request());
  CHECK_THAT(runner.log().back().text, Contains("only the live view rewinds"));
  runner.accept_restore_requests(true);
  runner.run_lua("restore('b1')");
  CHECK(runner.take_restore_request() == std::optional<std::string>("b1"));
  runner.run_lua("restore('nope')");
  CHECK_THAT(runner.log().back().text, Contains("no bookmark 'nope'") && Contains("b1"));
  // A restored run keeps the bookmarks, and bookmarks() lists them.
  auto restored = runner.restore(*runner.find_bookmark("b1"));
  CHECK(restored->find_bookmark("b1") != nullptr);
  restored->run_lua("say('%d %s %d', #bookmarks(), bookmarks()[1].name, bookmarks()[1].step)");
  CHECK(restored->log().back().text == "1 b1 100");
}

TEST_CASE("next_avalanche() asks the live view once per call; a headless run says so once") {
  const auto dir = fresh_dir("next_avalanche");
  const auto script = write_scenario(dir);
  app::Runner runner(options(script, {}));
  REQUIRE(runner.step());
  runner.run_lua("next_avalanche()");
  runner.run_lua("next_avalanche()");
  CHECK_FALSE(runner.take_next_avalanche_request());  // headless: nothing to slow down
  std::size_t notes = 0;
  for (std::size_t k = runner.log().first(); k < runner.log().end(); ++k)
    if (runner.log().at(k).text.find("next_avalanche(): only the live view") != std::string::npos) ++notes;
  CHECK(notes == 1);
  runner.accept_restore_requests(true);
  runner.run_lua("next_avalanche()");
  CHECK(runner.take_next_avalanche_request());
  CHECK_FALSE(runner.take_next_avalanche_request());  // taken once
  // A replay (restore) drops the request like every other request from the past.
  runner.run_lua("at(clock.rain + 0.02, function() next_avalanche() end)");
  for (int s = 0; s < 5; ++s) REQUIRE(runner.step());
  CHECK(runner.take_next_avalanche_request());
  auto restored = runner.restore(runner.snapshot());
  CHECK_FALSE(restored->take_next_avalanche_request());
}
