// Branches: the new lane of a fork writes, byte for byte, what a run that made its one change
// from the start writes; the lane that goes on writes what a run without branch() writes.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "app/app_test_support.hpp"
#include "app/runner.hpp"

using namespace rainslide;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path fresh_dir(const std::string& name) { return testing::fresh_dir("branch", name); }
using testing::read_file;
using testing::require_same_data;

// Lua state that decides the run (a counter and math.random), then `extra` at the end.
std::filesystem::path write_scenario(const std::filesystem::path& dir, const std::string& name,
                                     const std::string& extra) {
  const auto file = dir / (name + ".lua");
  std::ofstream(file) << "scenario { name = \"branch\", preset = \"sim1\", horizon = 12 }\n"
                         "local ticks = 0\n"
                         "every(0.5, function()\n"
                         "  ticks = ticks + 1\n"
                         "  if ticks % 5 == 0 then rain(0.5 + math.random()) end\n"
                         "end)\n"
                      << extra;
  return file;
}

app::RunOptions options(const std::filesystem::path& script, const std::filesystem::path& out) {
  return testing::small_slope_options(script, out);
}

void run_out(app::Runner& runner) {
  while (runner.step()) {
  }
  REQUIRE(runner.status() == app::RunStatus::kCompleted);
}

// Steps both lanes in turn until both are over.
void run_lanes(app::Runner& a, app::Runner& b) {
  bool more_a = true, more_b = true;
  while (more_a || more_b) {
    if (more_a) more_a = a.step();
    if (more_b) more_b = b.step();
  }
  REQUIRE(a.status() == app::RunStatus::kCompleted);
  REQUIRE(b.status() == app::RunStatus::kCompleted);
}

}  // namespace

TEST_CASE("a fork from a callback: lane B runs fn from that step, lane A goes on as without branch()") {
  const auto dir = fresh_dir("callback");
  {
    app::Runner plain(options(write_scenario(dir, "plain", "at(4, function() end)\n"), dir / "plain"));
    run_out(plain);
    app::Runner changed(options(write_scenario(dir, "changed", "at(4, function() rain(0); set { slope_angle = 36 } end)\n"),
                                dir / "changed"));
    run_out(changed);
  }
  const auto script = write_scenario(
      dir, "fork", "at(4, function() branch(function() rain(0); set { slope_angle = 36 } end, \"dry\") end)\n");
  app::Runner a(options(script, dir / "A"));
  std::optional<app::Runner::ForkRequest> request;
  while (!request && a.step()) request = a.take_fork_request();
  REQUIRE(request);
  CHECK(request->ordinal == 1);
  CHECK(request->label == "dry");
  CHECK(!request->line);
  CHECK(request->step == a.simulation().observables().step - 1);
  auto b = a.fork(*request, {}, dir / "B");
  CHECK(b->simulation().observables().step == a.simulation().observables().step);
  CHECK(b->simulation().params().rain_intensity == 0);
  CHECK(b->simulation().params().slope_angle == 36);
  CHECK(a.simulation().params().slope_angle == 34);
  run_lanes(a, *b);
  CHECK(!a.take_fork_request());
  CHECK(!b->take_fork_request());  // the replay's own branch() call asked for nothing
  b.reset();
  require_same_data(dir / "plain", dir / "A");
  require_same_data(dir / "changed", dir / "B");
  CHECK(read_file(dir / "A" / "timeseries.csv") != read_file(dir / "B" / "timeseries.csv"));
}

TEST_CASE("a fork from the ':' line, and one by a command, equal runs that made the change there") {
  const auto dir = fresh_dir("line");
  const auto script = write_scenario(dir, "s", "");
  constexpr std::int64_t kAt = 250;
  const auto run_with = [&](const std::string& name, const std::function<void(app::Runner&)>& change) {
    app::Runner r(options(script, dir / name));
    while (r.simulation().observables().step < kAt) REQUIRE(r.step());
    change(r);
    run_out(r);
  };
  run_with("plain", [](app::Runner& r) { r.run_lua("x = 1"); });
  run_with("line", [](app::Runner& r) { r.run_lua("x = 1 rain(0)"); });
  run_with("command", [](app::Runner& r) { r.apply(engine::SetRainIntensity{3}); });

  app::Runner a(options(script, dir / "A"));
  while (a.simulation().observables().step < kAt) REQUIRE(a.step());
  a.run_lua("x = 1 branch(function() rain(0) end)");
  const auto request = a.take_fork_request();
  REQUIRE(request);
  CHECK(request->line == std::optional<std::string>("x = 1 branch(function() rain(0) end)"));
  CHECK(request->step == kAt);
  auto b = a.fork(*request);  // no folder given: the next free one beside A's
  CHECK(b->options().out_dir == dir / "A.2");
  auto c = a.fork(engine::Command{engine::SetRainIntensity{3}}, {}, dir / "C");
  CHECK(c->simulation().observables().step == kAt);
  // B's journal says it is the branch side, then the line: a session or a rewind of B
  // replays B, not A.
  REQUIRE(b->journal().size() == 2);
  CHECK(std::get<app::BranchSide>(b->journal()[0].what).ordinal == 1);
  CHECK(std::get<app::LuaLine>(b->journal()[1].what).code == *request->line);
  run_lanes(*b, *c);
  run_out(a);
  b.reset();
  c.reset();
  require_same_data(dir / "plain", dir / "A");
  require_same_data(dir / "line", dir / "A.2");
  require_same_data(dir / "command", dir / "C");
}

TEST_CASE("branch() in the scenario's start forks nothing and says why") {
  const auto dir = fresh_dir("start");
  const auto script = write_scenario(dir, "s", "on_start(function() branch(function() rain(0) end) end)\n");
  app::Runner a(options(script, dir / "A"));
  REQUIRE(a.step());
  CHECK(!a.take_fork_request());
  bool said = false;
  for (std::size_t k = a.log().first(); k < a.log().end(); ++k)
    said = said || a.log().at(k).text.find("branch() at the start") != std::string::npos;
  CHECK(said);
  CHECK(a.simulation().params().rain_intensity > 0);
}

// docs/classroom.md, "What if the rain had stopped just before?": N to the first avalanche of
// sim1 (seed 1), E back to the step before it, F (the rain stopped there). The text promises:
// lane B slides too, at the same moment, and then has far fewer avalanches by t = 1300.
TEST_CASE("the classroom's what-if lesson: rain stopped just before the first avalanche") {
#ifdef RAINSLIDE_SANITIZE_BUILD
  // Two full-size sim1 lanes to t = 1300 take many minutes under the sanitizers; the forks
  // themselves are checked there by the tests above, the lesson's outcome by the Release build.
  WARN("cut short under the sanitizers");
  return;
#endif
  app::RunOptions o;
  o.scenario = "sim1";
  o.seed = 1;
  o.until = 1300;
  o.lua_dir = std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
  app::Runner run(o);
  const app::RunSnapshot start = run.snapshot();
  while (run.simulation().events().empty()) REQUIRE(run.step());
  const std::int64_t started = run.simulation().observables().step;  // N stops here (and on)
  auto a = run.restore(start, {}, started - 1);                       // E
  const double fork_time = a->simulation().observables().rain_time;
  CHECK(fork_time == Approx(977.23).margin(0.005));                   // as the text says
  auto b = a->fork(app::Runner::Change{engine::Command{engine::SetRainIntensity{0}}});  // F
  run_lanes(*a, *b);
  const auto& ea = a->simulation().events();
  const auto& eb = b->simulation().events();
  REQUIRE(!ea.empty());
  REQUIRE(!eb.empty());
  CHECK(eb.front().trigger_time == Approx(ea.front().trigger_time).margin(0.05));  // same moment
  CHECK(eb.size() * 3 < ea.size());  // "far fewer": 5 against 22 with seed 1
  std::int64_t moved_a = 0, moved_b = 0;
  for (const auto& e : ea) moved_a += e.particles;
  for (const auto& e : eb) moved_b += e.particles;
  CHECK(moved_b * 5 < moved_a);
}
