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
