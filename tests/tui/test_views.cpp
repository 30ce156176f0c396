// Views: bins, direction glyphs, legends; glyphs always carry the meaning, not only colour.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "tui/views.hpp"

using namespace rainslide::tui;

TEST_CASE("equal ramp bins over the range", "[views]") {
  const ViewScale s{0, 10};
  CHECK(ramp_bin(0, s) == 0);
  CHECK(ramp_bin(1.99, s) == 0);
  CHECK(ramp_bin(2, s) == 1);
  CHECK(ramp_bin(5, s) == 2);
  CHECK(ramp_bin(9.99, s) == 4);
  CHECK(ramp_bin(10, s) == 4);
  CHECK(ramp_bin(-5, s) == 0);
  CHECK(ramp_bin(15, s) == 4);
  CHECK(ramp_bin(3, ViewScale{1, 1}) == 2);  // uniform field: middle glyph
}

TEST_CASE("fixed bins: a value's class depends on the value alone", "[views]") {
  // Saturation: 0 - 0.2 - 0.4 - 0.6 - 0.8 - 0.99 (saturated) - 1.
  CHECK(saturation_bin(0) == 0);
  CHECK(saturation_bin(0.19) == 0);
  CHECK(saturation_bin(0.2) == 1);
  CHECK(saturation_bin(0.5) == 2);
  CHECK(saturation_bin(0.79) == 3);
  CHECK(saturation_bin(0.8) == 4);
  CHECK(saturation_bin(0.989) == 4);
  CHECK(saturation_bin(0.99) == 5);
  CHECK(saturation_bin(1) == 5);
  // w/m without a capacity: one class a decade, from < 0.1 to >= 1000.
  CHECK(water_decade_bin(0) == 0);
  CHECK(water_decade_bin(0.099) == 0);
  CHECK(water_decade_bin(0.1) == 1);
  CHECK(water_decade_bin(5) == 2);
  CHECK(water_decade_bin(10) == 3);
  CHECK(water_decade_bin(999) == 4);
  CHECK(water_decade_bin(1000) == 5);
  CHECK(water_decade_bin(3e6) == 5);
  // r_u in steps of 0.1, 0.5 and above together (a soil saturates at 0.52 by default).
  CHECK(pore_pressure_bin(0) == 0);
  CHECK(pore_pressure_bin(0.1) == 1);
  CHECK(pore_pressure_bin(0.26) == 2);
  CHECK(pore_pressure_bin(0.45) == 4);
  CHECK(pore_pressure_bin(0.52) == 5);
  CHECK(pore_pressure_bin(std::nan("")) == 0);
}

TEST_CASE("factor of safety bins: diverging at 1, flat ground apart", "[views]") {
  CHECK(safety_bin(0.5) == 0);  // < 0.9
  CHECK(safety_bin(0.9) == 1);
  CHECK(safety_bin(0.99) == 1);  // below 1 ...
  CHECK(safety_bin(1.0) == 2);
  CHECK(safety_bin(1.01) == 2);  // ... and just above it are different classes
  CHECK(safety_bin(1.1) == 3);
  CHECK(safety_bin(1.3) == 4);
  CHECK(safety_bin(1.6) == 5);
  CHECK(safety_bin(2.0) == 6);
  CHECK(safety_bin(1e9) == 6);
  CHECK(safety_bin(std::numeric_limits<double>::infinity()) == kSafetyFlat);
  CHECK(density_bin(0.1) == 0);
  CHECK(density_bin(0.9) == 2);
  CHECK(density_bin(1.0) == 2);
  CHECK(density_bin(1.5) == 4);
  // Every class has its own glyph and its own colour role.
  for (const Glyphs* g : {&unicode_glyphs(), &ascii_glyphs()}) {
    std::set<char32_t> glyphs;
    std::set<Role> roles;
    for (int k = 0; k <= 6; ++k) {
      glyphs.insert(safety_glyph(*g, k));
      roles.insert(safety_style(k).role);
    }
    glyphs.insert(safety_glyph(*g, kSafetyFlat));
    roles.insert(safety_style(kSafetyFlat).role);
    CHECK(glyphs.size() == 8);
    CHECK(roles.size() == 8);
    CHECK_FALSE(glyphs.count(g->moving_slow[0]));  // movers stay recognisable
  }
}

TEST_CASE("moving glyph points along the velocity on screen (y down)", "[views]") {
  const Glyphs& g = unicode_glyphs();
  CHECK(moving_glyph(g, 1, 0, 0.1) == U'→');
  CHECK(moving_glyph(g, 0, 1, 0.1) == U'↓');   // +y is down the screen
  CHECK(moving_glyph(g, -1, 0, 0.1) == U'←');
  CHECK(moving_glyph(g, 0, -1, 0.1) == U'↑');
  CHECK(moving_glyph(g, 1, 1, 0.1) == U'↘');
  CHECK(moving_glyph(g, -1, 1, 0.1) == U'↙');
  CHECK(moving_glyph(g, 1, -0.2, 0.1) == U'→');  // 11 degrees: still "right"
  CHECK(moving_glyph(g, 5, 0, kFastSpeed) == U'⇒');
  CHECK(moving_glyph(ascii_glyphs(), 5, 0, kFastSpeed) == U'M');
}

TEST_CASE("the ASCII glyph set is pure ASCII and states differ by glyph", "[views]") {
  for (const Glyphs* g : {&ascii_glyphs(), &unicode_glyphs()}) {
    std::set<char32_t> states{g->resting, g->resting_sparse, g->moving_slow[0], g->moving_fast[0],
                              g->follow, g->track};
    CHECK(states.size() == 6);
    std::set<char32_t> ramp(g->ramp.begin(), g->ramp.end());
    CHECK(ramp.size() == 5);
    std::set<char32_t> levels(g->levels.begin(), g->levels.end());
    CHECK(levels.size() == 6);
    std::set<char32_t> safety(g->safety.begin(), g->safety.end());
    CHECK(safety.size() == 7);
    CHECK_FALSE(safety.count(g->flat));
  }
  const Glyphs& a = ascii_glyphs();
  auto ascii = [](char32_t c) { return c >= 0x20 && c < 0x7F; };
  for (char32_t c : {a.horizontal, a.vertical, a.top_left, a.top_right, a.bottom_left,
                     a.bottom_right, a.resting, a.resting_sparse, a.follow, a.track, a.toe})
    CHECK(ascii(c));
  for (char32_t c : a.moving_slow) CHECK(ascii(c));
  for (char32_t c : a.moving_fast) CHECK(ascii(c));
  for (char32_t c : a.ramp) CHECK(ascii(c));
  for (char32_t c : a.levels) CHECK(ascii(c));
  for (char32_t c : a.safety) CHECK(ascii(c));
  CHECK(ascii(a.flat));
  for (char32_t c : a.bars) CHECK(ascii(c));
}

TEST_CASE("views cycle through all eight and back", "[views]") {
  View v = View::kState;
  std::set<std::string_view> names;
  for (int k = 0; k < kViewCount; ++k) {
    names.insert(view_name(v));
    CHECK(previous_view(next_view(v)) == v);
    v = next_view(v);
  }
  CHECK(v == View::kState);
  CHECK(names.size() == 8);
  // Water, then the pressure it builds, then the ground's FS, then the particle's.
  CHECK(next_view(View::kWater) == View::kPorePressure);
  CHECK(next_view(View::kPorePressure) == View::kInfiniteSlopeSafety);
  CHECK(next_view(View::kInfiniteSlopeSafety) == View::kSafety);
}

TEST_CASE("every view has a legend whose glyphs differ", "[views]") {
  for (bool capacity : {true, false}) {
    Snapshot s;
    s.toe = 60;
    s.has_water_capacity = capacity;
    for (int k = 0; k < kViewCount; ++k) {
      const View v = static_cast<View>(k);
      INFO(view_name(v) << (capacity ? " with a capacity" : " without"));
      const auto entries = legend(v, s, ViewScale{0, 1}, unicode_glyphs(), false);
      std::set<char32_t> glyphs;
      int symbols = 0;
      for (const auto& e : entries) {
        if (e.glyph == U' ') continue;  // a heading line
        glyphs.insert(e.glyph);
        ++symbols;
      }
      CHECK(symbols >= 3);
      CHECK(static_cast<int>(glyphs.size()) == symbols);
    }
  }
  Snapshot s;
  const auto with_follow = legend(View::kState, s, {}, unicode_glyphs(), true);
  bool found = false;
  for (const auto& e : with_follow) found = found || e.glyph == U'@';
  CHECK(found);
}

namespace {
std::vector<std::string> texts(const std::vector<LegendEntry>& entries) {
  std::vector<std::string> out;
  for (const auto& e : entries) out.push_back(e.text);
  return out;
}
}  // namespace

TEST_CASE("fixed-scale legends name the same bins in every frame", "[views]") {
  Snapshot s;
  s.has_water_capacity = true;
  const std::vector<std::string> water{"saturation S = water/capacity:",
                                       ">= 0.99: saturated, runs off",
                                       "0.8 .. 0.99",
                                       "0.6 .. 0.8",
                                       "0.4 .. 0.6",
                                       "0.2 .. 0.4",
                                       "0 .. 0.2"};
  CHECK(texts(legend(View::kWater, s, {}, unicode_glyphs(), false)) == water);
  // Whatever the particles hold and whatever scale is passed: the same lines.
  Snapshot other = s;
  other.saturation = {0.1, 0.9};
  other.water_ratio = {0.03, 0.27};
  CHECK(texts(legend(View::kWater, other, ViewScale{2.13, 2.23}, unicode_glyphs(), false)) ==
        water);
  CHECK(legend_note(View::kWater, s) == "fixed bins, mean/cell");
  for (int k = 0; k < kViewCount; ++k)  // fits the border of a 30-column legend box
    CHECK(legend_note(static_cast<View>(k), s).size() <= 24);
  Snapshot paper;
  const std::vector<std::string> decades{"w/m, unbounded (a decade each):",
                                         ">= 1000",
                                         "100 .. 1000",
                                         "10 .. 100",
                                         "1 .. 10",
                                         "0.1 .. 1",
                                         "< 0.1"};
  CHECK(texts(legend(View::kWater, paper, {}, unicode_glyphs(), false)) == decades);
  const auto pressure = texts(legend(View::kPorePressure, s, {}, unicode_glyphs(), false));
  REQUIRE(pressure.size() == 8);
  CHECK(pressure[0] == "r_u = u / sigma_n at the base");
  CHECK(pressure[1] == "(slip surface), lags the water:");
  CHECK(pressure[2] == ">= 0.5: near saturated");
  CHECK(pressure[7] == "0 .. 0.1");
}

TEST_CASE("both FS legends: which FS, the same bins, flat and moving apart", "[views]") {
  Snapshot s;
  s.toe = 60;
  const auto ground = legend(View::kInfiniteSlopeSafety, s, {}, unicode_glyphs(), false);
  const auto particle = legend(View::kSafety, s, {}, unicode_glyphs(), false);
  const std::vector<std::string> ground_text{"the ground alone, no contacts:",
                                             "< 0.9: neighbours hold it",
                                             "0.9 .. 1: neighbours hold it",
                                             "1 .. 1.1: just holds",
                                             "1.1 .. 1.25",
                                             "1.25 .. 1.5",
                                             "1.5 .. 2",
                                             ">= 2: safe",
                                             "flat runout: no slope",
                                             "moving: no static FS",
                                             "toe: runout zone beyond"};
  CHECK(texts(ground) == ground_text);
  REQUIRE(particle.size() == ground.size());
  CHECK(particle[0].text == "Eq. 2 with the contact forces:");
  CHECK(particle[1].text == "< 0.9: slides");
  for (std::size_t k = 1; k < ground.size(); ++k) {
    CHECK(particle[k].glyph == ground[k].glyph);  // same classes, same glyphs
    CHECK(particle[k].style == ground[k].style);
  }
  CHECK(ground[9].glyph == U'→');
  // Eleven lines: they fit the legend box of the 100 x 30 layout (11 rows inside).
  CHECK(ground.size() == 11);
}

TEST_CASE("ramp legend labels the bin edges", "[views]") {
  const auto entries = legend(View::kCohesion, Snapshot{}, ViewScale{0, 0.05}, unicode_glyphs(), false);
  REQUIRE(entries.size() >= 6);
  CHECK(entries[1].text == "0.040 .. 0.050");  // highest bin first
  CHECK(entries[5].text == "0 .. 0.010");
}

TEST_CASE("numbers are formatted compactly", "[views]") {
  CHECK(format_number(0) == "0");
  CHECK(format_number(3) == "3.00");
  CHECK(format_number(12.34) == "12.3");
  CHECK(format_number(1234) == "1234");
  CHECK(format_number(0.0123) == "0.012");
  CHECK(format_number(0.0001234) == "1.23e-04");
  CHECK(format_number(std::numeric_limits<double>::infinity()) == "inf");
}

// --- One table: names and captions; fixed scales from the parameters; legend = map ---

#include <fstream>
#include <sstream>

#include "tui/map.hpp"
#include "tui/screen.hpp"

namespace {
std::string read_doc(const char* relative) {
  std::ifstream in(std::string(RAINSLIDE_SOURCE_DIR) + "/" + relative);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A 20 x 10 slope with one resting particle at (5, 5) and a uniform surface field.
Snapshot field_slope(double friction_factor, double cohesion) {
  Snapshot s;
  s.slope_length = 20;
  s.slope_width = 10;
  s.grid_spacing = 1;
  s.static_friction_base = 1.15;
  s.friction_spread = 0.6;
  s.cohesion_low = 0.01;
  s.cohesion_noise = 0.01;
  s.surface_cell = 1;
  s.surface_nx = 20;
  s.surface_ny = 10;
  s.surface_friction_factor.assign(200, friction_factor);
  s.surface_cohesion.assign(200, cohesion);
  s.x = {5};
  s.y = {5};
  s.vx = s.vy = {0};
  s.water_ratio = s.saturation = s.pore_pressure_ratio = {0};
  s.safety = s.infinite_slope_safety = {3};
  s.static_friction = {1.15};
  s.cohesion = {cohesion};
  s.status = {rainslide::engine::ParticleStatus::kResting};
  return s;
}

// The glyph the map draws for the field value at the particle's cell.
char32_t map_glyph(View view, const Snapshot& s) {
  const MapTransform t = make_transform({0, 0, 20, 5}, 20, 10, Viewport{}, 1);
  CellBuffer b(20, 5);
  draw_map(b, t, s, view, view_scale(view, s), {}, unicode_glyphs());
  return b.at(t.col(5), t.row(5)).glyph;
}

// The legend entry whose text starts with `prefix`.
const LegendEntry* entry(const std::vector<LegendEntry>& entries, const std::string& prefix) {
  for (const auto& e : entries)
    if (e.text.rfind(prefix, 0) == 0) return &e;
  return nullptr;
}
}  // namespace

TEST_CASE("every view has a caption, in the help and in the docs", "[views]") {
  const std::string docs = read_doc("docs/classroom.md");
  REQUIRE_FALSE(docs.empty());
  CellBuffer help(200, 60);
  draw_help(help, unicode_glyphs());
  std::set<std::string_view> names;
  for (int k = 0; k < kViewCount; ++k) {
    const ViewInfo& v = view_info(static_cast<View>(k));
    INFO(v.name);
    CHECK(v.view == static_cast<View>(k));
    names.insert(v.name);
    CHECK_FALSE(v.caption.empty());
    CHECK_FALSE(v.brief.empty());
    CHECK(static_cast<int>(v.brief.size()) <= kBriefCaption);
    CHECK(v.caption.size() + 6 <= 114);  // the map box at 160 columns shows it whole
    for (char c : v.caption) CHECK(static_cast<unsigned char>(c) < 0x80);  // TERM=linux
    CHECK(help.contains(std::string(v.caption)));
    CHECK(docs.find(std::string(v.caption)) != std::string::npos);
  }
  CHECK(names.size() == static_cast<std::size_t>(kViewCount));
}

TEST_CASE("the friction and cohesion scales come from the parameters, not the frame", "[views]") {
  // Two frames whose fields span different ranges: the same scale, the same legend.
  Snapshot narrow = field_slope(1.0, 0.015);
  Snapshot wide = field_slope(1.0, 0.015);
  wide.surface_friction_factor[7] = 0.41;
  wide.surface_friction_factor[8] = 1.59;
  narrow.surface_friction_factor[7] = 0.99;
  for (View view : {View::kFriction, View::kCohesion}) {
    const ViewScale a = view_scale(view, narrow), b = view_scale(view, wide);
    CHECK(a.lo == b.lo);
    CHECK(a.hi == b.hi);
    std::vector<std::string> ta, tb;
    for (const auto& e : legend(view, narrow, a, unicode_glyphs(), false)) ta.push_back(e.text);
    for (const auto& e : legend(view, wide, b, unicode_glyphs(), false)) tb.push_back(e.text);
    CHECK(ta == tb);
  }
  // The ranges the engine draws the fields from (surface.hpp): f in 1 -/+ spread, c' in
  // [c, c + noise).
  CHECK(view_scale(View::kFriction, narrow).lo == Approx(0.4));
  CHECK(view_scale(View::kFriction, narrow).hi == Approx(1.6));
  CHECK(view_scale(View::kCohesion, narrow).lo == Approx(0.01));
  CHECK(view_scale(View::kCohesion, narrow).hi == Approx(0.02));
}

TEST_CASE("a field value gets the glyph its legend bin shows", "[views]") {
  // Friction: five bins of 0.24 over [0.4, 1.6], written from the parameters here.
  const double edges[6] = {0.4, 0.64, 0.88, 1.12, 1.36, 1.6};
  for (int k = 0; k < 5; ++k) {
    const Snapshot s = field_slope((edges[k] + edges[k + 1]) / 2, 0.015);
    const auto entries = legend(View::kFriction, s, view_scale(View::kFriction, s),
                                unicode_glyphs(), false);
    const LegendEntry* e = entry(entries, "f " + format_number(edges[k]) + " .. ");
    REQUIRE(e);
    CHECK(map_glyph(View::kFriction, s) == e->glyph);
  }
  // Cohesion: bins of 0.002 over [0.01, 0.02].
  for (int k = 0; k < 5; ++k) {
    const double lo = 0.01 + 0.002 * k;
    const Snapshot s = field_slope(1.0, lo + 0.001);
    const auto entries = legend(View::kCohesion, s, view_scale(View::kCohesion, s),
                                unicode_glyphs(), false);
    const LegendEntry* e = entry(entries, format_number(lo) + " .. ");
    REQUIRE(e);
    CHECK(map_glyph(View::kCohesion, s) == e->glyph);
  }
  // The FS views: a resting particle of FS 0.95 and 1.3 shows the "0.9 .. 1" and "1.25 .. 1.5"
  // glyphs of the legend.
  for (auto [fs, range] : {std::pair{0.95, "0.9 .. 1"}, std::pair{1.3, "1.25 .. 1.5"}}) {
    Snapshot s = field_slope(1.0, 0.015);
    s.safety = s.infinite_slope_safety = {fs};
    for (View view : {View::kSafety, View::kInfiniteSlopeSafety}) {
      const auto entries = legend(view, s, {}, unicode_glyphs(), false);
      const LegendEntry* e = entry(entries, range);
      REQUIRE(e);
      CHECK(map_glyph(view, s) == e->glyph);
    }
  }
}

TEST_CASE("the track of a followed particle has a glyph no view's classes use", "[views]") {
  for (const Glyphs* g : {&unicode_glyphs(), &ascii_glyphs()}) {
    std::set<char32_t> classes{g->resting, g->resting_sparse, g->follow, g->flat, g->toe};
    classes.insert(g->moving_slow.begin(), g->moving_slow.end());
    classes.insert(g->moving_fast.begin(), g->moving_fast.end());
    classes.insert(g->ramp.begin(), g->ramp.end());
    classes.insert(g->levels.begin(), g->levels.end());
    classes.insert(g->safety.begin(), g->safety.end());
    INFO(static_cast<std::uint32_t>(g->track) << (g->unicode ? " (unicode)" : " (ascii)"));
    CHECK(classes.count(g->track) == 0);
  }
}
