// The two-lane screen: panes tile, both maps have one size (so one scale), each lane's status is
// its own, and the chart puts lane B's marker where its value is on the shared scale.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "tui/lanes.hpp"

using namespace rainslide::tui;
using rainslide::engine::ParticleStatus;

namespace {

void check_tiling(int w, int h) {
  INFO(w << " x " << h);
  const LaneLayout l = compute_lane_layout(w, h);
  REQUIRE_FALSE(l.base.too_small);
  CHECK(l.side_by_side == (w >= kLanesSideBySideWidth));
  CHECK(l.base.map.w == l.map_b.w);
  CHECK(l.base.map.h == l.map_b.h);
  CHECK(l.base.status.empty());
  CHECK(l.base.legend.empty());
  const std::vector<Rect> panes{l.base.header, l.base.map, l.map_b, l.base.chart, l.base.log,
                                l.base.footer};
  std::vector<int> covered(static_cast<std::size_t>(w * h), 0);
  for (const Rect& r : panes) {
    REQUIRE(r.x >= 0);
    REQUIRE(r.y >= 0);
    REQUIRE(r.x + r.w <= w);
    REQUIRE(r.y + r.h <= h);
    for (int y = r.y; y < r.y + r.h; ++y)
      for (int x = r.x; x < r.x + r.w; ++x) ++covered[static_cast<std::size_t>(y * w + x)];
  }
  int blank = 0;
  for (int c : covered) {
    REQUIRE(c <= 1);  // nothing overlaps
    blank += c == 0;
  }
  CHECK(blank <= h);  // at most the odd column side by side
  CHECK(l.base.map.inner().h >= 2);
  CHECK(l.base.chart.inner().h >= 4);
}

// A 20 x 10 lattice at rest, raining at `rain`.
Snapshot lane(double rain, int events) {
  Snapshot s;
  s.run.state = "running";
  s.slope_length = 40;
  s.slope_width = 20;
  s.grid_spacing = 2;
  s.dt = 0.01;
  s.rain_intensity = rain;
  s.event_count = events;
  s.observables.rain_time = 20;
  s.slope.min_factor_of_safety = 1.25;
  s.surface_cell = 1;
  s.surface_nx = 40;
  s.surface_ny = 20;
  s.surface_friction_factor.assign(800, 1.0);
  s.surface_cohesion.assign(800, 0.0);
  s.static_friction_base = 1;
  s.dynamic_friction_base = 0.5;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) {
      s.x.push_back(1 + 2 * i);
      s.y.push_back(1 + 2 * j);
      s.vx.push_back(0);
      s.vy.push_back(0);
      s.water_ratio.push_back(0);
      s.saturation.push_back(0);
      s.pore_pressure_ratio.push_back(0);
      s.safety.push_back(2);
      s.infinite_slope_safety.push_back(1.25);
      s.static_friction.push_back(1);
      s.cohesion.push_back(0);
      s.status.push_back(ParticleStatus::kResting);
    }
  return s;
}

}  // namespace

TEST_CASE("the lane layout tiles every size, side by side from 120 columns", "[lanes]") {
  for (const int w : {60, 80, 100, 119, 120, 121, 160, 200})
    for (const int h : {20, 24, 30, 31, 48}) check_tiling(w, h);
}

TEST_CASE("each lane's map and status line show that lane", "[lanes]") {
  CellBuffer buf(160, 48);
  const Snapshot a = lane(1, 3), b = lane(0, 0);
  History ha, hb;
  UiState ui;
  ui.lanes = true;
  const LaneLayout l = draw_lane_screen(buf, {'A', "as it was", &a, &ha}, {'B', "rain stopped at t = 20", &b, &hb},
                                        ui, unicode_glyphs());
  const std::string top_a = buf.row_text(l.base.map.y, l.base.map.x, l.base.map.w);
  const std::string top_b = buf.row_text(l.map_b.y, l.map_b.x, l.map_b.w);
  CHECK(top_a.find("A: as it was") != std::string::npos);
  CHECK(top_b.find("B: rain stopped at t = 20") != std::string::npos);
  const int bottom = l.base.map.y + l.base.map.h - 1;
  const std::string status_a = buf.row_text(bottom, l.base.map.x, l.base.map.w);
  const std::string status_b = buf.row_text(bottom, l.map_b.x, l.map_b.w);
  CHECK(status_a.find("I 1") != std::string::npos);
  CHECK(status_a.find("events 3") != std::string::npos);
  CHECK(status_b.find("I 0 (dry)") != std::string::npos);
  CHECK(status_b.find("events 0") != std::string::npos);
  // Same maps, same scale: the resting lattice covers the same cells in both.
  const char32_t resting = unicode_glyphs().resting;
  int in_a = 0, in_b = 0;
  for (int y = l.base.map.y + 1; y < bottom; ++y)
    for (int x = 1; x < l.base.map.w - 1; ++x) {
      const bool ra = buf.at(l.base.map.x + x, y).glyph == resting;
      const bool rb = buf.at(l.map_b.x + x, y).glyph == resting;
      in_a += ra;
      in_b += rb;
      CHECK(ra == rb);
    }
  CHECK(in_a > 0);
  CHECK(in_a == in_b);
  CHECK(buf.row_text(47).find("X close B") != std::string::npos);
}

TEST_CASE("the lane chart: A as bars, B as a marker at its level on the shared scale", "[lanes]") {
  History ha, hb;
  for (int k = 0; k < 40; ++k) {
    ha.push({.time = 0.01 * k, .kinetic_energy = 8, .moving = 4, .rain_intensity = 1});
    hb.push({.time = 0.01 * k, .kinetic_energy = k < 20 ? 8.0 : 2.0, .moving = 0, .rain_intensity = k < 20 ? 1.0 : 0.0});
  }
  const Snapshot s = lane(1, 0);
  CellBuffer buf(60, 12);
  const Rect box{0, 0, 60, 12};  // inner 10 rows: KE 4, movers 2, rain 1 + 1, FS 2
  draw_lane_chart(buf, box, ha, hb, s, unicode_glyphs());
  const Rect in = box.inner();
  const int ke_rows = 4, first = in.x + 4;
  const char32_t mark = U'\u2022', full = unicode_glyphs().bars[8];
  // Column 0: both lanes at the maximum 8: B's marker in the top KE row.
  CHECK(buf.at(first, in.y).glyph == mark);
  // The last column: B at 2 of 8, a quarter of 4 rows: the bottom KE row; A's bar fills the rest.
  const int last = first + 39;
  CHECK(buf.at(last, in.y + ke_rows - 1).glyph == mark);
  for (int r = 0; r < ke_rows - 1; ++r) CHECK(buf.at(last, in.y + r).glyph == full);
  // Rain: lane A's row is full everywhere, lane B's empty after it stopped.
  const int rain_a = in.y + ke_rows + 2, rain_b = rain_a + 1;
  CHECK(buf.row_text(rain_a, in.x, 4) == "rn A");
  CHECK(buf.at(last, rain_a).glyph == full);
  CHECK(buf.at(first, rain_b).glyph == full);
  CHECK(buf.at(last, rain_b).glyph == U' ');
}
