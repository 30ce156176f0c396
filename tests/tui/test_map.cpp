// The slope map on an off-screen buffer, from hand-made snapshots.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>

#include "tui/map.hpp"

using namespace rainslide::tui;
using rainslide::engine::ParticleStatus;

namespace {

// A 100 x 50 slope; particles added one by one.
Snapshot slope() {
  Snapshot s;
  s.slope_length = 100;
  s.slope_width = 50;
  s.grid_spacing = 1;
  return s;
}

void add(Snapshot& s, double x, double y, ParticleStatus st = ParticleStatus::kResting,
         double vx = 0, double vy = 0, double safety = 3, double infinite_slope_safety = 3) {
  s.x.push_back(x);
  s.y.push_back(y);
  s.vx.push_back(vx);
  s.vy.push_back(vy);
  s.water_ratio.push_back(0);
  s.saturation.push_back(0);
  s.pore_pressure_ratio.push_back(0);
  s.safety.push_back(safety);
  s.infinite_slope_safety.push_back(infinite_slope_safety);
  s.static_friction.push_back(1);
  s.cohesion.push_back(0.01);
  s.status.push_back(st);
}

// The 64 x 16 map at (1, 1): 1.5625 length units per column, 3.125 per row (see test_viewport).
const Rect kArea{1, 1, 64, 16};

int non_blank(const CellBuffer& b, const Rect& r) {
  int n = 0;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x) n += b.at(x, y).glyph != U' ';
  return n;
}

}  // namespace

TEST_CASE("particles land in the cells the transform predicts", "[map]") {
  Snapshot s = slope();
  add(s, 10, 10);                                           // col 1 + 6, row 1 + 3
  add(s, 50, 25, ParticleStatus::kMoving, 5, 0);            // col 1 + 32, row 1 + 8, fast, right
  add(s, 20, 40, ParticleStatus::kMoving, 0, -0.5);         // col 1 + 12, row 1 + 12, slow, up
  add(s, 30, 30, ParticleStatus::kLeft);                    // not drawn
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  CellBuffer b(70, 20);
  draw_map(b, t, s, View::kState, {}, {}, unicode_glyphs());
  CHECK(b.at(7, 4).glyph == U'•');  // one particle where the grid had ~5: thinned out
  CHECK(b.at(33, 9).glyph == U'⇒');
  CHECK(b.at(13, 13).glyph == U'↑');
  CHECK(b.at(33, 9).style.role == Role::kMovingFast);
  CHECK(non_blank(b, kArea) == 3);
}

TEST_CASE("a cell with any moving particle shows motion - counts add up", "[map]") {
  Snapshot s = slope();
  add(s, 10.1, 10.1);
  add(s, 10.2, 10.2, ParticleStatus::kMoving, 0, 1);
  add(s, 10.3, 10.3);
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  const auto cells = aggregate(s, t);
  const MapCell& c = cells[3 * 64 + 6];
  CHECK(c.count == 3);
  CHECK(c.moving == 1);
  CHECK(c.max_speed == Approx(1));
  CHECK(c.min_safety == 3);
  CellBuffer b(70, 20);
  draw_map(b, t, s, View::kState, {}, {}, unicode_glyphs());
  CHECK(b.at(7, 4).glyph == U'↓');
}

TEST_CASE("factor of safety view: the weakest particle of a cell decides", "[map]") {
  Snapshot s = slope();
  add(s, 10.1, 10.1, ParticleStatus::kResting, 0, 0, 5);
  add(s, 10.2, 10.2, ParticleStatus::kResting, 0, 0, 1.2);  // 1.1 .. 1.25: class 3
  add(s, 40, 40, ParticleStatus::kResting, 0, 0, 1.01);     // 1 .. 1.1: class 2, just holds
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  CellBuffer b(70, 20);
  draw_map(b, t, s, View::kSafety, {}, {}, unicode_glyphs());
  CHECK(b.at(7, 4).glyph == U'░');
  CHECK(b.at(t.col(40), t.row(40)).glyph == U'▒');
  CHECK(b.at(t.col(40), t.row(40)).style.attrs & kBold);
}

TEST_CASE("the two FS views read their own factor and share the fixed bins", "[map]") {
  Snapshot s = slope();
  // Held by its neighbours: the ground alone would fail (0.95), with the contacts it holds (3).
  add(s, 10, 10, ParticleStatus::kResting, 0, 0, 3, 0.95);
  add(s, 40, 40, ParticleStatus::kResting, 0, 0, 0.99, 0.99);
  add(s, 60, 40, ParticleStatus::kResting, 0, 0, 1.01, 1.01);
  const double inf = std::numeric_limits<double>::infinity();
  add(s, 90, 10, ParticleStatus::kResting, 0, 0, inf, inf);  // flat runout ground
  add(s, 90, 40, ParticleStatus::kMoving, 1, 0, 0.5, 0.5);   // sliding
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  CellBuffer b(70, 20);
  auto at = [&](double x, double y) { return b.at(t.col(x), t.row(y)); };
  for (const Glyphs* g : {&unicode_glyphs(), &ascii_glyphs()}) {
    draw_map(b, t, s, View::kInfiniteSlopeSafety, {}, {}, *g);
    CHECK(at(10, 10).glyph == g->safety[1]);  // 0.9 .. 1
    CHECK(at(40, 40).glyph == g->safety[1]);
    CHECK(at(60, 40).glyph == g->safety[2]);  // 1 .. 1.1: 0.99 and 1.01 differ
    CHECK(at(40, 40).glyph != at(60, 40).glyph);
    CHECK(at(90, 10).glyph == g->flat);
    CHECK(at(90, 40).glyph == g->moving_slow[0]);  // a mover shows its heading, not a FS
    draw_map(b, t, s, View::kSafety, {}, {}, *g);
    CHECK(at(10, 10).glyph == g->safety[6]);  // >= 2: safe
    CHECK(at(40, 40).glyph == g->safety[1]);
    CHECK(at(60, 40).glyph == g->safety[2]);
    CHECK(at(90, 10).glyph == g->flat);
    CHECK(at(90, 40).glyph == g->moving_slow[0]);
  }
  CHECK(unicode_glyphs().safety[1] == U'▓');
  CHECK(ascii_glyphs().safety[1] == U'X');
  CHECK(ascii_glyphs().flat == U'_');
}

namespace {
// A wet slope with a capacity: particle k in the left half holds saturation `left`, in the
// right half `right`; two particles per map cell.
Snapshot wet(double left, double right) {
  Snapshot s = slope();
  s.has_water_capacity = true;
  for (int i = 0; i < 100; i += 4)
    for (int j = 0; j < 50; j += 4) {
      for (double dx : {0.2, 0.4}) {
        add(s, i + dx, j + 0.5);
        s.saturation.back() = i < 50 ? left : right;
        s.water_ratio.back() = 0.3 * s.saturation.back();
        s.pore_pressure_ratio.back() = 0.52 * s.saturation.back();
      }
    }
  return s;
}
}  // namespace

TEST_CASE("water view: a cell's glyph is its own saturation's, whatever the rest holds", "[map]") {
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  const int col = t.col(20.2), row = t.row(20.5);  // a cell of the left half
  CellBuffer dry_rest(70, 20), soaked_rest(70, 20);
  draw_map(dry_rest, t, wet(0.5, 0.0), View::kWater, {}, {}, unicode_glyphs());
  draw_map(soaked_rest, t, wet(0.5, 1.0), View::kWater, {}, {}, unicode_glyphs());
  // S = 0.5 lies in 0.4 .. 0.6, the third of 0 - 0.2 - 0.4 - 0.6 - 0.8 - 0.99 - 1.
  CHECK(dry_rest.at(col, row).glyph == U'▒');
  CHECK(soaked_rest.at(col, row).glyph == U'▒');
  CHECK(dry_rest.at(col, row).style == soaked_rest.at(col, row).style);
  // The right half: dry is the lowest class, saturated the water sign.
  CHECK(dry_rest.at(t.col(80.2), row).glyph == U'·');
  CHECK(soaked_rest.at(t.col(80.2), row).glyph == U'≈');
  // 0.985 is not yet saturated (>= 0.99): the densest block.
  CellBuffer almost(70, 20);
  draw_map(almost, t, wet(0.985, 0.995), View::kWater, {}, {}, ascii_glyphs());
  CHECK(almost.at(col, row).glyph == U'#');
  CHECK(almost.at(t.col(80.2), row).glyph == U'~');
}

TEST_CASE("water view: one particle's water moves only its own cell", "[map]") {
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  Snapshot s = wet(0.3, 0.7);
  CellBuffer before(70, 20), after(70, 20);
  draw_map(before, t, s, View::kWater, {}, {}, unicode_glyphs());
  const auto legend_before = legend(View::kWater, s, {}, unicode_glyphs(), false);
  // Particle 0 (cell of x = 0.2, y = 0.5) soaks up to saturation; its neighbour stays at 0.3.
  s.saturation[0] = 1.0;
  s.water_ratio[0] = 0.3;
  draw_map(after, t, s, View::kWater, {}, {}, unicode_glyphs());
  const auto legend_after = legend(View::kWater, s, {}, unicode_glyphs(), false);
  REQUIRE(legend_before.size() == legend_after.size());
  for (std::size_t k = 0; k < legend_before.size(); ++k)
    CHECK(legend_before[k].text == legend_after[k].text);
  int changed = 0;
  for (int y = kArea.y; y < kArea.y + kArea.h; ++y)
    for (int x = kArea.x; x < kArea.x + kArea.w; ++x)
      changed += !(before.at(x, y) == after.at(x, y));
  CHECK(changed == 1);
  // Mean of 1.0 and 0.3 = 0.65: 0.6 .. 0.8.
  CHECK(after.at(t.col(0.2), t.row(0.5)).glyph == U'▓');
  CHECK(before.at(t.col(0.2), t.row(0.5)).glyph == U'░');  // 0.3: 0.2 .. 0.4
}

TEST_CASE("water view without a capacity: decades of w/m", "[map]") {
  Snapshot s = slope();  // has_water_capacity false: the paper's unbounded water
  const double ratios[] = {0, 0.5, 5, 50, 500, 5e6};
  for (int k = 0; k < 6; ++k) {
    add(s, 5 + 15 * k, 25);
    s.water_ratio.back() = ratios[k];
  }
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  CellBuffer b(70, 20);
  draw_map(b, t, s, View::kWater, {}, {}, ascii_glyphs());
  const char32_t expected[] = {U'.', U':', U'+', U'*', U'#', U'~'};
  for (int k = 0; k < 6; ++k) {
    INFO("w/m = " << ratios[k]);
    CHECK(b.at(t.col(5 + 15 * k), t.row(25)).glyph == expected[k]);
  }
}

TEST_CASE("pore pressure view: fixed 0.1 bins of r_u, mean per cell", "[map]") {
  Snapshot s = wet(0.5, 1.0);  // r_u = 0.26 on the left, 0.52 on the right
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  CellBuffer b(70, 20);
  draw_map(b, t, s, View::kPorePressure, {}, {}, unicode_glyphs());
  CHECK(b.at(t.col(20.2), t.row(20.5)).glyph == U'▒');  // 0.2 .. 0.3
  CHECK(b.at(t.col(80.2), t.row(20.5)).glyph == U'≈');  // >= 0.5
  CHECK(b.at(t.col(80.2), t.row(20.5)).style.role == Role::kWater5);
}

TEST_CASE("density of an undisturbed lattice reads 'as built' everywhere inside", "[map]") {
  Snapshot s = slope();
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 50; ++j) add(s, i + 0.5, j + 0.5);
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  CellBuffer b(70, 20);
  draw_map(b, t, s, View::kState, {}, {}, unicode_glyphs());
  for (int row = kArea.y; row < kArea.y + kArea.h; ++row)
    for (int col = kArea.x; col < kArea.x + kArea.w; ++col)
      REQUIRE(b.at(col, row).glyph == U'●');  // the full grid: dense everywhere, edges too
  draw_map(b, t, s, View::kDensity, {}, {}, unicode_glyphs());
  for (int row = kArea.y + 1; row < kArea.y + kArea.h - 1; ++row)
    for (int col = kArea.x + 1; col < kArea.x + kArea.w - 1; ++col)
      REQUIRE(b.at(col, row).glyph == unicode_glyphs().ramp[2]);  // 0.9 .. 1.1
  // Twice the particles on the left half: piled up there.
  Snapshot d = s;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) add(d, i + 0.25, j + 0.25);
  draw_map(b, t, d, View::kDensity, {}, {}, unicode_glyphs());
  CHECK(b.at(kArea.x + 10, kArea.y + 8).glyph == unicode_glyphs().ramp[4]);
  CHECK(b.at(kArea.x + 50, kArea.y + 8).glyph == unicode_glyphs().ramp[2]);
}

TEST_CASE("surface field views follow the field - dim where bare", "[map]") {
  Snapshot s = slope();
  s.surface_cell = 1;
  s.surface_nx = 100;
  s.surface_ny = 50;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 50; ++j) s.surface_cohesion.push_back(i);  // grows downslope
  s.surface_friction_factor.assign(5000, 1.0);
  add(s, 1, 25);
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  CellBuffer b(70, 20);
  const ViewScale scale{0, 99};
  draw_map(b, t, s, View::kCohesion, scale, {}, unicode_glyphs());
  const int row = kArea.y + 8;
  CHECK(b.at(kArea.x, row).glyph == unicode_glyphs().ramp[0]);
  CHECK(b.at(kArea.x + 63, row).glyph == unicode_glyphs().ramp[4]);
  CHECK(b.at(kArea.x + 32, row).glyph == unicode_glyphs().ramp[2]);
  CHECK(b.at(kArea.x + 63, row).style.attrs & kDim);
  CHECK(b.at(t.col(1), t.row(25)).style.attrs & kBold);  // a particle sits there
}

TEST_CASE("the followed particle and its track are drawn on top", "[map]") {
  Snapshot s = slope();
  add(s, 10, 10);
  add(s, 60, 20, ParticleStatus::kMoving, 1, 0);
  std::vector<std::pair<double, double>> track{{30, 20}, {45, 20}, {60, 20}};
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  CellBuffer b(70, 20);
  draw_map(b, t, s, View::kState, {}, MapOverlay{1, &track}, ascii_glyphs());
  CHECK(b.at(t.col(60), t.row(20)).glyph == U'@');
  CHECK(b.at(t.col(30), t.row(20)).glyph == ascii_glyphs().track);
  CHECK(b.at(t.col(45), t.row(20)).glyph == ascii_glyphs().track);
  CHECK(b.at(t.col(10), t.row(10)).glyph == U',');  // a lone resting particle: sparse
}

TEST_CASE("picking the particle under a click", "[map]") {
  Snapshot s = slope();
  add(s, 10, 10);
  add(s, 12, 10);
  add(s, 80, 40, ParticleStatus::kLeft);
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  CHECK(pick_particle(s, t, t.col(10), t.row(10)) == 0);
  CHECK(pick_particle(s, t, t.col(12), t.row(10)) == 1);
  CHECK_FALSE(pick_particle(s, t, t.col(80), t.row(40)).has_value());  // left: not pickable
  CHECK_FALSE(pick_particle(s, t, 0, 0).has_value());                  // outside the map
}

// --- The untouched lattice draws uniform at every terminal size (no resampling artefacts) ---

#include "engine/simulation.hpp"
#include "tui/screen.hpp"

namespace {

// The map cells whose world rectangle lies wholly inside the lattice's footprint
// [0, nx spacing) x [0, ny spacing): the cells that straddle its edge (one cell wide) may show
// a part-filled cell, every other one must read the same.
struct Footprint {
  int inside = 0;             // cells wholly inside
  std::set<char32_t> glyphs;  // what they show
  int particles_outside = 0;  // non-blank cells wholly outside it (must be 0)
};

Footprint footprint(const CellBuffer& b, const MapTransform& t, double lx, double ly) {
  Footprint f;
  const Rect& a = t.area;
  for (int r = a.y; r < a.y + a.h; ++r) {
    for (int c = a.x; c < a.x + a.w; ++c) {
      const double x0 = t.x0 + (c - a.x) * t.per_col, y0 = t.y0 + (r - a.y) * t.per_row;
      const double x1 = x0 + t.per_col, y1 = y0 + t.per_row;
      const char32_t g = b.at(c, r).glyph;
      if (x0 >= 0 && y0 >= 0 && x1 <= lx && y1 <= ly) {
        ++f.inside;
        f.glyphs.insert(g);
      } else if ((x0 >= lx || y0 >= ly || x1 <= 0 || y1 <= 0) && g != U' ' && g != U'┊') {
        ++f.particles_outside;
      }
    }
  }
  return f;
}

}  // namespace

TEST_CASE("the untouched lattice draws uniform at every terminal width and height", "[map]") {
  for (const char* preset : {"default", "sim3"}) {
    const rainslide::engine::Simulation sim(rainslide::engine::preset(preset));
    const Snapshot s = make_snapshot(sim, {});
    const auto& p = sim.params();
    const double lx = p.grid_nx * p.grid_spacing, ly = p.grid_ny * p.grid_spacing;
    for (int h : {20, 24, 30, 48, 60}) {
      for (int w = 60; w <= 200; ++w) {
        INFO(preset << " at " << w << " x " << h);
        for (View view : {View::kState, View::kDensity}) {
          CellBuffer b(w, h);
          UiState ui;
          ui.view = view;
          History history;
          const Layout l = draw_screen(b, s, ui, history, unicode_glyphs());
          const MapTransform t = map_transform(ui, s, l);
          // Whole spacings per cell at zoom 1, the x0 and y0 on the lattice.
          const double n = t.per_col / p.grid_spacing;
          CHECK(n == Approx(std::round(n)));
          const Footprint f = footprint(b, t, lx, ly);
          CHECK(f.inside > 0);
          CHECK(f.particles_outside == 0);
          // The state view: every cell "at rest" (not sparse); the density view: "as built".
          const char32_t expected =
              view == View::kState ? unicode_glyphs().resting : unicode_glyphs().ramp[2];
          CHECK(f.glyphs == std::set<char32_t>{expected});
        }
      }
    }
  }
}

TEST_CASE("zoomed in, the lattice shows with regular gaps", "[map]") {
  const rainslide::engine::Simulation sim(rainslide::engine::preset("default"));
  const Snapshot s = make_snapshot(sim, {});
  for (double zoom : {1.5, 2.25, 3.375, 5.0625}) {
    INFO("zoom " << zoom);
    Viewport v;
    v.zoom = zoom;
    v.centre_x = 25;
    v.centre_y = 25;
    const MapTransform t = make_transform({0, 0, 120, 40}, 100, 50, v, 1.0);
    CellBuffer b(120, 40);
    draw_map(b, t, s, View::kState, {}, {}, unicode_glyphs());
    // Along a row inside the lattice the occupied columns come at one period: a cell narrower
    // than the spacing is spacing / k, so a particle every k columns, exactly.
    // (Rows narrower than the spacing alternate occupied and empty rows likewise: take the
    // first occupied row below the top.)
    std::vector<int> occupied;
    for (int row = 10; row < 30 && occupied.empty(); ++row)
      for (int c = 0; c < 120; ++c)
        if (b.at(c, row).glyph != U' ' && b.at(c, row).glyph != U'┊') occupied.push_back(c);
    REQUIRE(occupied.size() > 3);
    std::set<int> gaps;
    for (std::size_t k = 1; k < occupied.size(); ++k) gaps.insert(occupied[k] - occupied[k - 1]);
    if (t.per_col >= 1) {
      CHECK(gaps == std::set<int>{1});  // cells at least a spacing wide: no gap at all
    } else {
      CHECK(gaps == std::set<int>{static_cast<int>(std::lround(1 / t.per_col))});
    }
    // The density reads the lattice's, 1, wherever a cell lies inside it.
    draw_map(b, t, s, View::kDensity, {}, {}, unicode_glyphs());
    const Footprint f = footprint(b, t, 50, 50);
    CHECK(f.glyphs == std::set<char32_t>{unicode_glyphs().ramp[2]});
  }
}
