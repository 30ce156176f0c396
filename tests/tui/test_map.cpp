// The slope map on an off-screen buffer, from hand-made snapshots.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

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

void add(Snapshot& s, double x, double y, ParticleStatus st = ParticleStatus::kResting, double vx = 0,
         double vy = 0, double safety = 3) {
  s.x.push_back(x);
  s.y.push_back(y);
  s.vx.push_back(vx);
  s.vy.push_back(vy);
  s.water_ratio.push_back(0);
  s.safety.push_back(safety);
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
  add(s, 10.2, 10.2, ParticleStatus::kResting, 0, 0, 1.1);  // 1.05 .. 1.2: bin 3
  add(s, 40, 40, ParticleStatus::kResting, 0, 0, 1.01);     // < 1.05: bin 4
  const MapTransform t = make_transform(kArea, 100, 50, Viewport{});
  CellBuffer b(70, 20);
  draw_map(b, t, s, View::kSafety, {}, {}, unicode_glyphs());
  CHECK(b.at(7, 4).glyph == unicode_glyphs().ramp[3]);
  CHECK(b.at(t.col(40), t.row(40)).glyph == unicode_glyphs().ramp[4]);
  CHECK(b.at(t.col(40), t.row(40)).style.attrs & kBold);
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
  CHECK(b.at(t.col(30), t.row(20)).glyph == U'.');
  CHECK(b.at(t.col(45), t.row(20)).glyph == U'.');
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
