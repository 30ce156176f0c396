// Views: bins, direction glyphs, legends; glyphs always carry the meaning, not only colour.
#include <catch2/catch.hpp>

#include <limits>
#include <set>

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

TEST_CASE("factor of safety bins: low is about to go", "[views]") {
  CHECK(safety_bin(0.5) == 4);
  CHECK(safety_bin(1.04) == 4);
  CHECK(safety_bin(1.05) == 3);
  CHECK(safety_bin(1.19) == 3);
  CHECK(safety_bin(1.2) == 2);
  CHECK(safety_bin(1.6) == 1);
  CHECK(safety_bin(2.0) == 0);
  CHECK(safety_bin(std::numeric_limits<double>::infinity()) == 0);
  CHECK(density_bin(0.1) == 0);
  CHECK(density_bin(0.9) == 2);
  CHECK(density_bin(1.0) == 2);
  CHECK(density_bin(1.5) == 4);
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
  }
  const Glyphs& a = ascii_glyphs();
  auto ascii = [](char32_t c) { return c >= 0x20 && c < 0x7F; };
  for (char32_t c : {a.horizontal, a.vertical, a.top_left, a.top_right, a.bottom_left,
                     a.bottom_right, a.resting, a.resting_sparse, a.follow, a.track, a.toe})
    CHECK(ascii(c));
  for (char32_t c : a.moving_slow) CHECK(ascii(c));
  for (char32_t c : a.moving_fast) CHECK(ascii(c));
  for (char32_t c : a.ramp) CHECK(ascii(c));
  for (char32_t c : a.bars) CHECK(ascii(c));
}

TEST_CASE("views cycle through all six and back", "[views]") {
  View v = View::kState;
  std::set<std::string_view> names;
  for (int k = 0; k < kViewCount; ++k) {
    names.insert(view_name(v));
    CHECK(previous_view(next_view(v)) == v);
    v = next_view(v);
  }
  CHECK(v == View::kState);
  CHECK(names.size() == 6);
}

TEST_CASE("every view has a legend whose glyphs differ", "[views]") {
  Snapshot s;
  s.toe = -1;
  for (int k = 0; k < kViewCount; ++k) {
    const View v = static_cast<View>(k);
    const auto entries = legend(v, s, ViewScale{0, 1}, unicode_glyphs(), false);
    std::set<char32_t> glyphs;
    int symbols = 0;
    for (const auto& e : entries) {
      if (e.glyph == U' ') continue;  // a heading line
      glyphs.insert(e.glyph);
      ++symbols;
    }
    CHECK(symbols >= 3);
    // The safety legend shows "moving" with an arrow; the rest must be distinct symbols.
    CHECK(static_cast<int>(glyphs.size()) == symbols);
  }
  const auto with_follow = legend(View::kState, s, {}, unicode_glyphs(), true);
  bool found = false;
  for (const auto& e : with_follow) found = found || e.glyph == U'@';
  CHECK(found);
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
