// The whole frame on an off-screen buffer: panes present, values shown, size notice, ASCII mode.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "tui/panels.hpp"
#include "tui/screen.hpp"
#include "tui/theme.hpp"

using namespace rainslide::tui;
using rainslide::engine::ParticleStatus;

namespace {

Snapshot small_run() {
  Snapshot s;
  s.run.scenario = "sim1";
  s.run.seed = 42;
  s.run.until = 3000;
  s.run.state = "paused";
  s.run.paused = true;
  s.run.speed = 10;
  s.run.behind = 0.25;
  s.run.log = {{LogEntry::Kind::kEvent, 12.5, "event 3 started"},
               {LogEntry::Kind::kError, 13.0, "scenarios/x.lua:12: attempt to call nil"}};
  s.slope_length = 100;
  s.slope_width = 50;
  s.dt = 0.01;
  s.rain_intensity = 0;
  s.observables.step = 1234;
  s.observables.rain_time = 11.5;
  s.observables.dynamics_time = 12.34;
  s.observables.kinetic_energy = 2.5e-4;
  s.observables.moving = 7;
  s.observables.triggered = 99;
  s.observables.left = 3;
  s.slope.mean_static_friction = 1.15;
  s.slope.mean_dynamic_friction = 0.65;
  // The friction field: f = 1.2 on the slope (x < toe = 60), 0.5 on the flat runout beyond.
  s.static_friction_base = 1.15;
  s.dynamic_friction_base = 0.65;
  s.effective_stress = true;
  s.surface_cell = 1;
  s.surface_nx = 100;
  s.surface_ny = 50;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 50; ++j) s.surface_friction_factor.push_back(i < 60 ? 1.2 : 0.5);
  s.surface_cohesion.assign(s.surface_friction_factor.size(), 0.01);
  s.observables.total_water = 0.0146;
  s.event_count = 4;
  // cgs, a soil with a capacity, half full; the ground under three particles would fail alone.
  s.units = rainslide::engine::Units::kCgs;
  s.has_water_capacity = true;
  s.slope_angle = 22;
  s.toe = 60;
  s.slope.mean_saturation = 0.5;
  s.slope.mean_pore_pressure_ratio = 0.26;
  s.slope.max_pore_pressure_ratio = 0.3;
  s.slope.min_factor_of_safety = 0.95;
  s.slope.below_one = 3;
  for (int k = 0; k < 10; ++k) {
    s.x.push_back(5 + k);
    s.y.push_back(25);
    s.vx.push_back(k == 0 ? 2 : 0);
    s.vy.push_back(0);
    s.water_ratio.push_back(0.15);
    s.saturation.push_back(0.5);
    s.pore_pressure_ratio.push_back(0.26);
    s.safety.push_back(1.5);
    s.infinite_slope_safety.push_back(0.95);
    s.static_friction.push_back(1.1);
    s.cohesion.push_back(0.01);
    s.status.push_back(k == 0 ? ParticleStatus::kMoving : ParticleStatus::kResting);
  }
  return s;
}

std::string value_of(const std::vector<StatusLine>& lines, const std::string& label) {
  for (const auto& l : lines)
    if (l.label == label) return l.value;
  return "<missing " + label + ">";
}

}  // namespace

TEST_CASE("clocks show the step's decimals", "[screen]") {
  CHECK(format_clock(12.345678, 0.01) == "12.35");
  CHECK(format_clock(1, 0.001) == "1.000");
  CHECK(format_clock(0.5, 0.1) == "0.50");  // never fewer than two
}

TEST_CASE("status lines carry the run's numbers with their units", "[screen]") {
  const auto lines = status_lines(small_run());
  CHECK(value_of(lines, "rain clock") == "11.50 s of 3000 s");
  CHECK(value_of(lines, "dyn. clock") == "12.34 s");
  CHECK(value_of(lines, "step") == "1234  (dt 0.010 s)");
  CHECK(value_of(lines, "slope") == "22 deg, toe x 60 cm");
  CHECK(value_of(lines, "rain I") == "0  (dry)");
  CHECK(value_of(lines, "water") == "0.015 g, mean S 0.50");
  CHECK(value_of(lines, "r_u") == "0.26 mean, 0.30 max");
  CHECK(value_of(lines, "inf-slope FS") == "0.950 min (3 < 1)");
  // mu f (1 - r_u) with f the field's mean over the sloped ground: 1.15 x 1.2 x (1 - 0.26).
  CHECK(value_of(lines, "eff. mu_s") == "1.0212 slope field");
  CHECK(value_of(lines, "eff. mu_d") == "0.5772 slope field");
  CHECK(value_of(lines, "kinetic E") == "2.50e-04 erg");
  CHECK(value_of(lines, "moving") == "7  triggered 99");
  CHECK(value_of(lines, "left") == "3  events 4");
  CHECK(lines.size() == 13);
  // Ranks are 0 .. n-1, each once: a box of k rows shows exactly the k most important lines.
  std::set<int> ranks;
  for (const auto& l : lines) ranks.insert(l.rank);
  CHECK(ranks.size() == lines.size());
  CHECK(*ranks.rbegin() == static_cast<int>(lines.size()) - 1);
}

TEST_CASE("the effective friction is the field's: it stays when particles leave", "[screen]") {
  Snapshot s = small_run();
  const std::string before = value_of(status_lines(s), "eff. mu_s");
  // The strongest particles leave (the engine's particle mean would fall); the field stays.
  for (int k = 0; k < 8; ++k) s.status[static_cast<std::size_t>(k)] = ParticleStatus::kLeft;
  s.slope.mean_static_friction = 0.4;
  CHECK(value_of(status_lines(s), "eff. mu_s") == before);
  CHECK(status_friction(s, 1.0) == Approx(1.2 * (1 - 0.26)));
  s.effective_stress = false;  // Eq. 9 drivers: no 1 - r_u
  CHECK(status_friction(s, 1.0) == Approx(1.2));
}

TEST_CASE("status lines in the paper's units and water", "[screen]") {
  Snapshot s = small_run();
  s.units = rainslide::engine::Units::kModel;
  s.has_water_capacity = false;
  s.toe = -1;
  s.observables.total_water = 123.4;
  s.slope.min_factor_of_safety = std::nan("");  // nothing on sloped ground
  s.slope.below_one = 0;
  const auto lines = status_lines(s);
  CHECK(value_of(lines, "rain clock") == "11.50 of 3000");
  CHECK(value_of(lines, "dyn. clock") == "12.34");
  CHECK(value_of(lines, "slope") == "22 deg");
  CHECK(value_of(lines, "water") == "123 total (no capacity)");
  CHECK(value_of(lines, "r_u") == "0  (no capacity)");
  CHECK(value_of(lines, "inf-slope FS") == "none on a slope");
  CHECK(value_of(lines, "kinetic E") == "2.50e-04 model units");
}

namespace {
// The status box's rows as drawn: label -> value text (trailing blanks cut).
std::map<std::string, std::string> drawn_status(const CellBuffer& b, const Rect& box) {
  std::map<std::string, std::string> out;
  const Rect in = box.inner();
  for (int y = in.y; y < in.y + in.h; ++y) {
    std::string label = b.row_text(y, in.x, kStatusLabelWidth);
    std::string value = b.row_text(y, in.x + kStatusLabelWidth, in.w - kStatusLabelWidth);
    while (!label.empty() && label.back() == ' ') label.pop_back();
    while (!value.empty() && value.back() == ' ') value.pop_back();
    if (!label.empty()) out[label] = value;
  }
  return out;
}
}  // namespace

TEST_CASE("the status panel drops or shortens lines - never clips them", "[screen]") {
  const Snapshot s = small_run();
  const auto lines = status_lines(s);
  for (auto [w, h] : {std::pair{100, 30}, std::pair{80, 24}, std::pair{kMinWidth, kMinHeight}}) {
    INFO(w << " x " << h);
    CellBuffer b(w, h);
    UiState ui;
    History history;
    const Layout l = draw_screen(b, s, ui, history, unicode_glyphs());
    const auto drawn = drawn_status(b, l.status);
    CHECK(static_cast<int>(drawn.size()) ==
          std::min<int>(l.status.inner().h, static_cast<int>(lines.size())));
    for (const auto& line : lines) {
      const auto it = drawn.find(line.label);
      if (it == drawn.end()) {
        CHECK(line.rank >= l.status.inner().h);  // dropped: only the least important go
        continue;
      }
      INFO(line.label);
      CHECK((it->second == line.value || it->second == line.short_value));
    }
    // The lines that matter most for the lesson are there at every size.
    for (const char* label : {"rain clock", "rain I", "inf-slope FS", "water"})
      CHECK(drawn.count(label));
    if (h >= 24) CHECK(drawn.count("slope"));
  }
  // At 100 x 30 all of them, in full.
  CellBuffer b(100, 30);
  UiState ui;
  History history;
  const Layout l = draw_screen(b, s, ui, history, unicode_glyphs());
  const auto drawn = drawn_status(b, l.status);
  REQUIRE(drawn.size() == lines.size());
  for (const auto& line : lines) CHECK(drawn.at(line.label) == line.value);
  CHECK(b.contains("eff. mu = mu f (1 - r_u)"));  // what "eff." means, in the box's border
}

TEST_CASE("a 100 x 30 frame has map - status - legend - chart - log and key hints", "[screen]") {
  const Snapshot s = small_run();
  UiState ui;
  History h;
  for (int k = 0; k < 50; ++k) h.push(0.01 * k, k == 25 ? 1.0 : 0.0, k == 25 ? 9 : 0);
  CellBuffer b(100, 30);
  const Layout l = draw_screen(b, s, ui, h, unicode_glyphs());
  CHECK_FALSE(l.too_small);
  CHECK(b.row_text(0).find("sim1") != std::string::npos);
  CHECK(b.row_text(0).find("PAUSED") != std::string::npos);
  CHECK(b.contains("slope: at rest / moving"));
  CHECK(b.contains("status"));
  CHECK(b.contains("legend: at rest / moving"));
  CHECK(b.contains("at rest (held by friction)"));
  CHECK(b.contains("step         1234"));
  CHECK(b.contains("rain I       0"));
  CHECK(b.contains("KE max 1.00 erg, moving max 9"));
  CHECK(b.contains("dyn. time 0 .. 0.490 s"));
  CHECK(b.contains("event 3 started"));
  CHECK(b.contains("! 13.0 scenarios/x.lua:12"));
  CHECK(b.row_text(29).find("q quit") != std::string::npos);
  CHECK(b.row_text(0).find("behind") == std::string::npos);  // paused: nothing to lag
  // The strip chart's peak column reaches the top of the KE rows with a full block.
  const Rect in = l.chart.inner();
  bool full = false;
  for (int x = in.x; x < in.x + in.w; ++x) full = full || b.at(x, in.y).glyph == U'█';
  CHECK(full);
  // The particles: nine resting in a thin line (sparse glyph), one moving right (slowly).
  CHECK(b.contains("•"));
  CHECK(b.contains("→"));
}

TEST_CASE("the header: state, speed and how far a running view lags", "[screen]") {
  Snapshot s = small_run();
  s.run.state = "running";
  s.run.paused = false;
  UiState ui;
  ui.speed_index = 6;  // 10x
  CellBuffer b(100, 30);
  History h;
  draw_screen(b, s, ui, h, unicode_glyphs());
  CHECK(b.row_text(0).find("RUNNING  speed 10x  behind 0.2 s") != std::string::npos);
}

TEST_CASE("the ':' line replaces the key hints", "[screen]") {
  UiState ui;
  ui.command.open();
  bool submitted = false;
  for (char c : std::string("rain(0)")) ui.command.feed(c, submitted);
  CellBuffer b(100, 30);
  History h;
  draw_screen(b, small_run(), ui, h, unicode_glyphs());
  CHECK(b.row_text(29).rfind(":rain(0)", 0) == 0);
  CHECK(b.at(8, 29).style.attrs & kReverse);  // the cursor after the text
}

TEST_CASE("following shows the particle's state in the map's top border", "[screen]") {
  UiState ui;
  set_follow(ui, 0);
  CellBuffer b(100, 30);
  History h;
  draw_screen(b, small_run(), ui, h, unicode_glyphs());
  // Moving: its speed, and what holds it back (dynamic friction) where a static factor of
  // safety would read as "holds"; the rest of the line in full from follow_line.
  CHECK(b.contains("#0 moving |v| 2.00, mu_d governs (no static FS)"));
  CHECK(follow_line(small_run(), 0) ==
        "#0 moving |v| 2.00, mu_d governs (no static FS) S 0.500 r_u 0.260 (5.0, 25.0)");
  // The view's caption stays in the bottom border.
  CHECK(b.contains(std::string(view_info(View::kState).brief)));
  CHECK_FALSE(b.contains("FS 1.50"));
  CHECK(b.contains("followed particle"));
  set_follow(ui, 3);
  draw_screen(b, small_run(), ui, h, unicode_glyphs());
  // The position comes last: the border (61 cells at 100 x 30) clips it first.
  CHECK(follow_line(small_run(), 3) ==
        "#3 at rest FS 1.50, inf-slope FS 0.950 S 0.500 r_u 0.260 (8.0, 25.0)");
  CHECK(b.contains("#3 at rest FS 1.50, inf-slope FS 0.950 S 0.500 r_u 0.260"));
  // Flat ground and the paper's water.
  Snapshot s = small_run();
  s.safety[3] = s.infinite_slope_safety[3] = std::numeric_limits<double>::infinity();
  s.has_water_capacity = false;
  CHECK(follow_line(s, 3) ==
        "#3 at rest FS none (no load), inf-slope FS flat w/m 0.150 (8.0, 25.0)");
  s.status[3] = ParticleStatus::kLeft;
  CHECK(follow_line(s, 3) == "#3 has left the slope");
}

TEST_CASE("the strip chart: the least FS falls through the FS = 1 line", "[screen]") {
  // The least infinite-slope FS falls from 1.4 to 0.9 over 31 steps; the chart is 35 wide at
  // 100 x 30 (31 columns after the labels), so each of its first columns is one step.
  History h;
  for (int k = 0; k < 31; ++k) h.push(0.01 * (k + 1), 0, 0, 1.4 - 0.5 * k / 30.0);
  Snapshot s = small_run();
  s.slope.min_factor_of_safety = 0.85;  // the frame notes this into the newest step
  UiState ui;
  CellBuffer b(100, 30);
  const Layout l = draw_screen(b, s, ui, h, unicode_glyphs());
  CHECK(h.samples().back().min_safety == 0.85);
  const Rect in = l.chart.inner();
  REQUIRE(in.h == 5);  // KE 2 rows, moving 1, FS 2
  const int top = in.y + 3, bottom = in.y + 4, first = in.x + 4, last = in.x + in.w - 1;
  CHECK(b.row_text(top, in.x, 4) == "FS>1");
  CHECK(b.row_text(bottom, in.x, 4) == " <1 ");
  // FS 1.4 on the fixed 0.5 .. 1.5 scale: (1.4 - 0.5) x 16 = 14.4 -> 14 eighths: the lower row
  // full, 6/8 of the upper one.
  CHECK(b.at(first, bottom).glyph == U'█');
  CHECK(b.at(first, top).glyph == U'▆');
  CHECK(b.at(first, top).style.role == Role::kChartSafety);
  // FS 0.85: 5.6 -> 6 eighths, all in the lower row: the upper row is empty, the bar says
  // "below 1".
  CHECK(b.at(last, top).glyph == U' ');
  CHECK(b.at(last, bottom).glyph == U'▆');
  CHECK(b.at(last, bottom).style.role == Role::kBad);
}

TEST_CASE("the strip chart's title is shortened, never clipped", "[screen]") {
  History h;
  h.push(0.01, 0.254, 26);
  UiState ui;
  CellBuffer b(100, 30);  // chart box 35 wide: 31 cells for " title "
  draw_screen(b, small_run(), ui, h, unicode_glyphs());
  CHECK_FALSE(b.contains("KE max 0.254 erg, moving max 26"));  // 31 + 2 blanks: too long
  CHECK(b.contains("max KE 0.254 erg, moving 26 "));
  CellBuffer wide(140, 30);
  draw_screen(wide, small_run(), ui, h, unicode_glyphs());
  CHECK(wide.contains("KE max 0.254 erg, moving max 26 "));
}

TEST_CASE("too small: says the size and what it needs - centred", "[screen]") {
  CellBuffer b(30, 8);
  History h;
  const Layout l = draw_screen(b, small_run(), UiState{}, h, unicode_glyphs());
  CHECK(l.too_small);
  CHECK(b.contains("terminal too small: 30 x 8"));
  CHECK(b.contains("need 60 x 20"));
  CHECK(b.contains("q quits"));
  // "terminal too small: 30 x 8" is 26 wide: columns 2..27 of 30.
  CHECK(b.row_text(2, 2, 8) == "terminal");
}

TEST_CASE("with the ASCII glyph set nothing outside ASCII reaches the screen", "[screen]") {
  UiState ui;
  set_follow(ui, 0);
  ui.help = true;
  for (bool capacity : {true, false}) {
    Snapshot s = small_run();
    s.has_water_capacity = capacity;
    for (int v = 0; v < kViewCount; ++v) {
      ui.view = static_cast<View>(v);
      for (auto [w, h] : {std::pair{100, 30}, std::pair{80, 24}}) {
        CellBuffer b(w, h);
        History history;
        for (int k = 0; k < 200; ++k) history.push(k, k % 17, k % 5, 0.8 + 0.004 * k);
        draw_screen(b, s, ui, history, ascii_glyphs());
        for (int y = 0; y < b.height(); ++y)
          for (int x = 0; x < b.width(); ++x) REQUIRE(b.at(x, y).glyph < 0x7F);
      }
    }
  }
}

TEST_CASE("colour tiers: NO_COLOR wins - then what the terminal offers", "[screen]") {
  CHECK(choose_tier(true, 256, nullptr) == ColourTier::k256);
  CHECK(choose_tier(true, 8, nullptr) == ColourTier::k8);
  CHECK(choose_tier(true, 256, "1") == ColourTier::kNone);
  CHECK(choose_tier(true, 256, "") == ColourTier::k256);  // empty NO_COLOR does not count
  CHECK(choose_tier(false, 0, nullptr) == ColourTier::kNone);
  for (int r = 0; r < static_cast<int>(Role::kCount); ++r) {
    const RoleColours c = role_colours(static_cast<Role>(r));
    CHECK(c.fg8 >= -1);
    CHECK(c.fg8 <= 7);
    CHECK(c.fg256 >= -1);
    CHECK(c.fg256 <= 255);
  }
  // Without colour the moving and danger roles still stand out by attributes.
  CHECK(role_colours(Role::kMovingFast).mono_attrs != kNone);
  CHECK(role_colours(Role::kRamp4).mono_attrs != kNone);
}

TEST_CASE("log lines wrap at word boundaries - newest at the bottom", "[screen]") {
  const auto rows = wrap_text("the slope failed at 46 degrees (tan = 1.04)", 20, 4);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0] == "the slope failed at");
  CHECK(rows[1] == "    46 degrees (tan");
  CHECK(rows[2] == "    = 1.04)");
  const auto lines = wrap_text("error\nstack traceback:", 40, 2);
  REQUIRE(lines.size() == 2);
  CHECK(lines[1] == "  stack traceback:");
  CellBuffer b(30, 5);
  std::vector<LogEntry> log{{LogEntry::Kind::kInfo, 1, "old line"},
                            {LogEntry::Kind::kScript, 2, "a long script message that needs two rows"}};
  draw_log(b, {0, 0, 30, 5}, log, unicode_glyphs());
  CHECK(b.row_text(1, 1, 28).rfind("- 1.00 old line", 0) == 0);
  CHECK(b.row_text(2, 1, 28).rfind("> 2.00 a long script message", 0) == 0);
  CHECK(b.row_text(3, 1, 28).rfind("    that needs two rows", 0) == 0);
}

TEST_CASE("the strip chart shows rain, water and friction rows as room allows", "[screen]") {
  // chart_rows: the four rows every chart has, then rain, water, friction, then wider KE.
  CHECK(chart_rows(4).kinetic_energy == 1);
  CHECK_FALSE(chart_rows(4).rain);
  CHECK((chart_rows(5).rain && !chart_rows(5).water));
  CHECK((chart_rows(7).friction && chart_rows(7).kinetic_energy == 1));
  CHECK(chart_rows(9).kinetic_energy == 3);
  auto labels = [](int w, int h) {
    CellBuffer b(w, h);
    UiState ui;
    History history;
    for (int k = 0; k < 40; ++k)
      history.push({.time = 0.01 * k, .kinetic_energy = 0, .moving = 0, .min_safety = 1.3,
                    .rain_intensity = 1, .water = 0.001 * k});
    const Layout l = draw_screen(b, small_run(), ui, history, unicode_glyphs());
    std::set<std::string> out;
    const Rect in = l.chart.inner();
    for (int y = in.y; y < in.y + in.h; ++y) {
      std::string label = b.row_text(y, in.x, 4);
      while (!label.empty() && label.back() == ' ') label.pop_back();
      if (!label.empty()) out.insert(label);
    }
    return out;
  };
  CHECK(labels(160, 48) == std::set<std::string>{"KE", "mov", "rain", "wat", "mu_s", "FS>1", " <1"});
  CHECK(labels(kMinWidth, kMinHeight) == std::set<std::string>{"KE", "mov", "FS>1", " <1"});
  CHECK(labels(100, 30) == std::set<std::string>{"KE", "mov", "rain", "FS>1", " <1"});
}
