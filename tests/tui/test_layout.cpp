// Pane layout: panes tile the screen, nothing overlaps, and the minimum size is enforced.
#include <catch2/catch.hpp>

#include <vector>

#include "tui/layout.hpp"

using namespace rainslide::tui;

namespace {
void check_tiling(int w, int h) {
  const Layout l = compute_layout(w, h);
  REQUIRE_FALSE(l.too_small);
  const std::vector<Rect> panes{l.header, l.map, l.status, l.legend, l.chart, l.log, l.footer};
  std::vector<int> covered(static_cast<std::size_t>(w * h), 0);
  for (const Rect& r : panes) {
    REQUIRE(r.x >= 0);
    REQUIRE(r.y >= 0);
    REQUIRE(r.x + r.w <= w);
    REQUIRE(r.y + r.h <= h);
    for (int y = r.y; y < r.y + r.h; ++y)
      for (int x = r.x; x < r.x + r.w; ++x) ++covered[static_cast<std::size_t>(y * w + x)];
  }
  for (int c : covered) REQUIRE(c == 1);  // every cell in exactly one pane
  // Boxes need room for a border and some content.
  REQUIRE(l.map.inner().w >= 20);
  REQUIRE(l.map.inner().h >= 8);
  REQUIRE(l.legend.inner().h >= 2);
  REQUIRE(l.chart.inner().h >= 4);
}
}  // namespace

TEST_CASE("the 100 x 30 classroom layout", "[layout]") {
  const Layout l = compute_layout(100, 30);
  CHECK(l.header == Rect{0, 0, 100, 1});
  CHECK(l.footer == Rect{0, 29, 100, 1});
  CHECK(l.map.x == 0);
  CHECK(l.map.y == 1);
  CHECK(l.status.inner().h == 11);  // all status lines fit
  CHECK(l.status.x == l.map.x + l.map.w);
  check_tiling(100, 30);
}

TEST_CASE("panes tile the screen at every size from the minimum up", "[layout]") {
  for (int w = kMinWidth; w <= 220; w += 7)
    for (int h = kMinHeight; h <= 70; h += 3) check_tiling(w, h);
  check_tiling(kMinWidth, kMinHeight);
}

TEST_CASE("below the minimum only the notice is shown", "[layout]") {
  CHECK(compute_layout(30, 8).too_small);
  CHECK(compute_layout(kMinWidth - 1, 40).too_small);
  CHECK(compute_layout(200, kMinHeight - 1).too_small);
  CHECK(compute_layout(0, 0).too_small);
  CHECK_FALSE(compute_layout(kMinWidth, kMinHeight).too_small);
}
