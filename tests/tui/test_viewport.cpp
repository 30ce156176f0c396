// World <-> cell transform, pan and zoom, checked against hand-worked numbers.
#include <catch2/catch.hpp>

#include "tui/viewport.hpp"

using namespace rainslide::tui;

TEST_CASE("the whole slope fits the map with the cell aspect kept", "[viewport]") {
  // 64 x 16 cells for a 100 x 50 slope: 100/64 = 1.5625 per column, 50/(16*2) = 1.5625 too.
  const Rect area{1, 2, 64, 16};
  const MapTransform t = make_transform(area, 100, 50, Viewport{});
  CHECK(t.per_col == Approx(1.5625));
  CHECK(t.per_row == Approx(3.125));
  CHECK(t.x0 == Approx(0));
  CHECK(t.y0 == Approx(0));
  CHECK(t.col(0.0) == 1);
  CHECK(t.col(99.9) == 64);
  CHECK(t.row(0.0) == 2);
  CHECK(t.row(49.9) == 17);
  CHECK(t.col(10.0) == 1 + 6);   // floor(10 / 1.5625) = 6
  CHECK(t.row(10.0) == 2 + 3);   // floor(10 / 3.125) = 3
  CHECK(t.world_x(1) == Approx(0.78125));
  CHECK(t.world_y(2) == Approx(1.5625));
}

TEST_CASE("a wide map is limited by the height", "[viewport]") {
  // 100 x 10 cells for 100 x 50: rows limit, 50 / 20 = 2.5 per column, centred.
  const MapTransform t = make_transform({0, 0, 100, 10}, 100, 50, Viewport{});
  CHECK(t.per_col == Approx(2.5));
  CHECK(t.x0 == Approx(50 - 2.5 * 50));
  CHECK(t.y0 == Approx(0));
}

TEST_CASE("zoom and pan", "[viewport]") {
  const Rect area{0, 0, 64, 16};
  Viewport v;
  zoom_by(v, 2);
  MapTransform t = make_transform(area, 100, 50, v);
  CHECK(t.per_col == Approx(1.5625 / 2));
  CHECK(t.x0 == Approx(50 - 0.78125 * 32));  // still centred on the slope's middle
  pan(v, t, 100, 50, 1, 0);  // one eighth of the visible 50 length units
  CHECK(*v.centre_x == Approx(50 + 6.25));
  pan(v, t, 100, 50, 0, -1);  // one eighth of the visible 25 width units
  CHECK(*v.centre_y == Approx(25 - 3.125));
  for (int k = 0; k < 100; ++k) pan(v, t, 100, 50, 1, 0);
  CHECK(*v.centre_x == Approx(100));  // stays on the slope
  zoom_by(v, 1000);
  CHECK(v.zoom == kMaxZoom);
  zoom_by(v, 1e-6);
  CHECK(v.zoom == kMinZoom);
  CHECK_FALSE(v.centre_x.has_value());  // fully out: centred again
}

TEST_CASE("an empty domain still gives a finite transform", "[viewport]") {
  const MapTransform t = make_transform({0, 0, 10, 10}, 0, 0, Viewport{});
  CHECK(t.per_col > 0);
  CHECK(t.col(0) == 5);
}
