// Interventions and assets from the UI are journaled like any command: session.lua replays them
// to the same files byte for byte, and the summary names what was hit.
#include <catch2/catch.hpp>
#include <fstream>

#include "app/app_test_support.hpp"
#include "app/runner.hpp"

using namespace rainslide;
using Catch::Matchers::Contains;

namespace {

void run_out(app::Runner& runner, const std::function<void(app::Runner&, std::int64_t)>& outside = {}) {
  do {
    if (outside) outside(runner, runner.simulation().observables().step);
  } while (runner.step());
  REQUIRE(runner.status() == app::RunStatus::kCompleted);
}

engine::Intervene intervention(engine::InterventionKind kind, double x, double y, double w,
                               double h, double amount = 0) {
  return {kind, {x, y, w, h}, amount};
}

}  // namespace

TEST_CASE("session.lua replays interventions and assets applied from the view, byte for byte") {
  const auto dir = testing::fresh_dir("intervene", "session");
  const auto script = dir / "village.lua";
  std::ofstream(script) << "scenario { name = \"village\", preset = \"sim1\", horizon = 6 }\n";
  using K = engine::InterventionKind;
  {
    app::Runner original(testing::small_slope_options(script, dir / "run"));
    run_out(original, [](app::Runner& r, std::int64_t step) {
      if (step == 10) r.apply(engine::PlaceAsset{"house", {16, 0, 4, 8}});
      if (step == 20) r.apply(intervention(K::kRoots, 0, 0, 2, 8, 0.01));
      if (step == 30) r.apply(intervention(K::kDrain, 0, 0, 3, 8, 0.3));
      if (step == 40) r.apply(intervention(K::kWall, 12.5, 0, 0, 4));
      if (step == 50) r.apply(intervention(K::kLoad, 2, 0, 2, 8, 1e-4));
      if (step == 60) r.apply(intervention(K::kCut, 6, 0, 1, 8));
      if (step == 70) r.apply(engine::UndoIntervention{});  // the cut comes back
      if (step == 80) r.run_lua("cut { x = 6, y = 0, w = 1, h = 4 }");
    });
    CHECK(original.journal().size() == 8);
    CHECK(original.simulation().observables().removed > 0);
  }
  const std::string session = testing::read_file(dir / "run" / "session.lua");
  CHECK_THAT(session, Contains("intervene = \"wall\", x = 12.5"));
  CHECK_THAT(session, Contains("undo = true"));
  CHECK_THAT(session, Contains("asset = \"house\""));
  app::RunOptions replay;
  replay.scenario = (dir / "run" / "session.lua").string();
  replay.out_dir = dir / "replay";
  replay.lua_dir = std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
  {
    app::Runner replayed(replay);
    run_out(replayed);
    CHECK(replayed.journal().size() == 8);
    const auto lines = app::assets_summary(replayed.simulation());
    REQUIRE(lines.size() == 1);
    CHECK_THAT(lines[0], Contains("house: "));
  }
  testing::require_same_data(dir / "run", dir / "replay");
  CHECK(testing::read_file(dir / "run" / "log.txt").find("asset house: ") != std::string::npos);
}

namespace {

// scenarios/save_the_village.lua with TRY set; lane A and the lane its branch() asks for, run out.
struct Lesson {
  std::unique_ptr<app::Runner> a, b;
};

Lesson save_the_village(const std::string& attempt) {
  const auto dir = testing::fresh_dir("village", attempt);
  std::string text = testing::read_file(std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "scenarios" /
                                        "save_the_village.lua");
  const std::string line = "TRY = TRY or \"drain\"";
  const auto at = text.find(line);
  REQUIRE(at != std::string::npos);
  text.replace(at, line.size(), "TRY = \"" + attempt + "\"");
  std::ofstream(dir / "village.lua") << text;
  app::RunOptions o;
  o.scenario = (dir / "village.lua").string();
  o.out_dir = dir / "A";
  o.lua_dir = std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
  Lesson l;
  l.a = std::make_unique<app::Runner>(o);
  std::optional<app::Runner::ForkRequest> request;
  while (!request && l.a->step()) request = l.a->take_fork_request();
  REQUIRE(request);
  l.b = l.a->fork(*request, {}, dir / "B");
  bool more_a = true, more_b = true;
  while (more_a || more_b) {
    if (more_a) more_a = l.a->step();
    if (more_b) more_b = l.b->step();
  }
  return l;
}

}  // namespace

TEST_CASE("save the village: left alone the slope fails into it, a drain, a wall and roots save it") {
#ifdef RAINSLIDE_SANITIZE_BUILD
  // Six lanes take some 13 s under the sanitizers: the wall (walls, hits and a fork at once)
  // runs there, the Release build asserts all three.
  const auto attempts = {"wall"};
#else
  const auto attempts = {"drain", "wall", "roots"};
#endif
  for (const char* attempt : attempts) {
    CAPTURE(attempt);
    const Lesson l = save_the_village(attempt);
    const engine::Simulation &a = l.a->simulation(), &b = l.b->simulation();
    // Lane A did nothing: the slope failed (FS < 1 somewhere) and the village was hit.
    CHECK_FALSE(a.hits().empty());
    CHECK(a.interventions().applied.empty());
    REQUIRE(b.interventions().applied.size() == 1);
    CHECK(b.hits().empty());
    const std::string said = testing::read_file(l.b->options().out_dir / "log.txt");
    CHECK_THAT(said, Contains("the village is safe"));
    int moved_a = 0, moved_b = 0;
    for (const auto& e : a.events()) moved_a += e.particles;
    for (const auto& e : b.events()) moved_b += e.particles;
    if (std::string(attempt) == "drain") {
      // Low water, low pore pressure: FS stays above 1 and nothing slides.
      CHECK(b.events().empty());
      CHECK(b.slope_state().min_factor_of_safety > 1);
      CHECK(b.slope_state().max_pore_pressure_ratio <= 0.2 * b.params().saturated_pore_pressure_ratio + 1e-12);
    } else if (std::string(attempt) == "wall") {
      // The wall changes no FS: the slope fails as in lane A; the wall stops the runout.
      CHECK(moved_b * 10 > moved_a * 8);
      CHECK(b.wall_force() > 0);
      for (int i = 0; i < b.particles().size(); ++i) CHECK(b.particles().x[i] < 23);
    } else {
      // Roots: more cohesion, FS higher; a few small slides, far fewer than lane A's.
      CHECK(moved_b * 3 < moved_a);
    }
  }
}
