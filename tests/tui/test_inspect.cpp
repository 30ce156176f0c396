// Inspect mode: the cursor moves instead of the view, the panel shows what the engine holds at
// the cursor, the intervention keys send the Lua line for the brush, walls and assets show.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "engine/simulation.hpp"
#include "tui/glyphs.hpp"
#include "tui/inspect.hpp"
#include "tui/screen.hpp"
#include "tui/ui_state.hpp"

using namespace rainslide;
using namespace rainslide::tui;
using Catch::Matchers::Contains;

namespace {

engine::Params small_slope() {
  engine::Params p = engine::preset("sim1");
  p.grid_nx = 10;
  p.grid_ny = 6;
  p.slope_length = 20;
  p.slope_width = 6;
  p.toe = 12;
  return p;
}

Response press(UiState& ui, Key key, const Snapshot& s, const Layout& l) {
  return handle_input(ui, InputEvent{key}, s, l);
}

std::string number_17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

TEST_CASE("inspect mode: arrows move the cursor, not the view, and the keys send the brush's line",
          "[inspect]") {
  engine::Simulation sim(small_slope());
  const Snapshot s = make_snapshot(sim, {});
  const Layout l = compute_layout(120, 40);
  UiState ui;
  // Outside inspect mode the intervention keys only say how to start.
  CHECK_THAT(press(ui, 'c', s, l).text, Contains("p first"));
  CHECK(press(ui, 'p', s, l).request == Request::kNone);
  REQUIRE(ui.inspect.on);
  CHECK(ui.inspect.x == 10.5);  // the slope's middle cell (surface cells of 1)
  CHECK(ui.inspect.y == 3.5);
  ui.viewport.zoom = 2;  // zoomed in, the arrows would pan
  const Viewport before = ui.viewport;
  press(ui, keys::kLeft, s, l);
  press(ui, keys::kLeft, s, l);
  press(ui, keys::kUp, s, l);
  CHECK(ui.inspect.x == 8.5);
  CHECK(ui.inspect.y == 2.5);
  CHECK(ui.viewport.centre_x == before.centre_x);
  CHECK(ui.viewport.centre_y == before.centre_y);
  // The brush of side 2 around (8.5, 2.5): [7.5, 9.5) x [1.5, 3.5).
  const Response cut = press(ui, 'c', s, l);
  CHECK(cut.request == Request::kRunLua);
  CHECK(cut.text == "cut { x = 7.5, y = 1.5, w = 2, h = 2 }");
  CHECK(press(ui, 'w', s, l).text == "wall { x = 9.5, y = 1.5, h = 2 }");
  CHECK(press(ui, 'm', s, l).text ==
        "add_load { x = 7.5, y = 1.5, w = 2, h = 2, mass = " + number_17(sim.params().mass) + " }");
  CHECK(press(ui, 'u', s, l).text == "undo()");
  press(ui, ')', s, l);
  CHECK(ui.inspect.brush == 4);
  CHECK(press(ui, 'H', s, l).text == "asset { name = \"house 1\", x = 6.5, y = 0.5, w = 4, h = 4 }");
  // Cut to the slope at its edges.
  for (int k = 0; k < 30; ++k) press(ui, keys::kDown, s, l);
  CHECK(ui.inspect.y == 5.5);
  CHECK(brush_region(ui.inspect, s).y + brush_region(ui.inspect, s).h == 6);
  press(ui, 'p', s, l);
  CHECK_FALSE(ui.inspect.on);
}

TEST_CASE("the inspect panel shows the engine's ground, water and force balance at the cursor",
          "[inspect]") {
  engine::Simulation sim(small_slope());
  for (int k = 0; k < 20; ++k) sim.step();
  const Snapshot s = make_snapshot(sim, {});
  Inspect in;
  in.on = true;
  in.x = 3.4;  // nearest particle: (3.5, 1.5), id 3 * 6 + 1
  in.y = 1.6;
  const int i = 19;
  REQUIRE(particle_at(s, in.x, in.y) == i);
  const auto lines = inspect_lines(in, s);
  const auto value = [&](const std::string& label) {
    for (const InspectLine& l : lines)
      if (l.label == label) return l.value;
    return std::string("(none)");
  };
  const engine::Simulation::ForceBalance b = sim.force_balance(i);
  CHECK(value("driving") == format_number(b.driving));
  CHECK(value("resisting") == format_number(b.resisting));
  char fs[64];
  std::snprintf(fs, sizeof fs, "%.3f  inf-slope %.3f", sim.factor_of_safety(i),
                sim.infinite_slope_factor_of_safety(i));
  CHECK(value("FS") == fs);
  CHECK(value("cohesion") == format_number(sim.surface().cohesion(3, 1)));
  CHECK(value("slope") == format_number(sim.params().slope_angle) + " deg");
  CHECK_THAT(value("particle"), Contains("#19 at rest"));
  // Beyond the toe: flat, and nobody there.
  in.x = 15.5;
  const auto runout = inspect_lines(in, s);
  REQUIRE(runout.size() == 5);
  CHECK(runout[3].label == "slope");
  CHECK(runout[3].value == "0 deg (runout)");
  CHECK(runout[4].value == "none (bare ground)");
}

TEST_CASE("the FS sparkline: 0 at the bottom, 1 at mid height, 2 and more full", "[inspect]") {
  const Glyphs& g = unicode_glyphs();
  const std::u32string line = fs_sparkline({0.0, 1.0, 2.0, 5.0, INFINITY}, 10, g);
  REQUIRE(line.size() == 5);
  CHECK(line[0] == g.bars[1]);
  CHECK(line[1] == g.bars[5]);  // 1/2 of 7 eighths, rounded: 4
  CHECK(line[2] == g.bars[8]);
  CHECK(line[3] == g.bars[8]);
  CHECK(line[4] == g.bars[8]);
  CHECK(fs_sparkline({1, 1, 1}, 2, g).size() == 2);  // the newest that fit
}

TEST_CASE("the screen draws walls and assets, and the inspect panel in the legend's place",
          "[inspect]") {
  engine::Simulation sim(small_slope());
  sim.apply(engine::Intervene{engine::InterventionKind::kWall, {14, 0, 0, 6}, 0});
  sim.apply(engine::PlaceAsset{"village", {16, 0, 3, 6}});
  sim.step();
  const Snapshot s = make_snapshot(sim, {});
  REQUIRE(s.interventions.size() == 1);
  REQUIRE(s.assets.size() == 1);
  CellBuffer buf(120, 40);
  UiState ui;
  History history;
  ui.inspect.on = true;
  ui.inspect.x = 2.5;
  ui.inspect.y = 2.5;
  const Layout layout = draw_screen(buf, s, ui, history, unicode_glyphs());
  const MapTransform t = map_transform(ui, s, layout);
  CHECK(buf.at(t.col(14), t.row(3)).glyph == unicode_glyphs().vertical);  // the wall
  CHECK(buf.at(t.col(17.5), t.row(3)).glyph == U'V');                      // the village
  CHECK(buf.contains("inspect"));
  CHECK(buf.contains("particle  #14 at rest"));  // (2.5, 2.5): id 2 * 6 + 2
  CHECK(buf.contains("hit 0/1"));                // the status panel counts the asset's hits
}
