// The off-screen cell buffer: UTF-8 handling, clipping, text placement.
#include <catch2/catch.hpp>

#include "tui/cell_buffer.hpp"

using namespace rainslide::tui;

TEST_CASE("UTF-8 decodes to code points and back", "[cell_buffer]") {
  CHECK(decode_utf8("a\xC3\xA9\xE2\x86\x92") == U"a\u00E9\u2192");  // a é →
  CHECK(decode_utf8("\xF0\x9F\x98\x80") == U"\U0001F600");
  CHECK(encode_utf8(U"a\u00E9\u2192\U0001F600") == "a\xC3\xA9\xE2\x86\x92\xF0\x9F\x98\x80");
  // A stray continuation byte and a truncated sequence become U+FFFD, nothing is lost silently.
  CHECK(decode_utf8("x\x80y") == U"x\uFFFDy");
  CHECK(decode_utf8("ab\xE2\x86") == U"ab\uFFFD");
}

TEST_CASE("writes outside the buffer are clipped", "[cell_buffer]") {
  CellBuffer b(4, 2);
  b.put(-1, 0, U'X', {});
  b.put(4, 0, U'X', {});
  b.put(0, 2, U'X', {});
  CHECK_FALSE(b.contains("X"));
  CHECK(b.at(10, 10).glyph == U' ');
  b.put(3, 1, U'Z', {Role::kBad, kBold});
  CHECK(b.at(3, 1).glyph == U'Z');
  CHECK(b.at(3, 1).style == Style{Role::kBad, kBold});
}

TEST_CASE("text is clipped to the width and counts cells - not bytes", "[cell_buffer]") {
  CellBuffer b(6, 1);
  CHECK(b.text(1, 0, "h\xC3\xA9llo world", {}) == 5);  // room for 5 cells from column 1
  CHECK(b.row_text(0) == " h\xC3\xA9llo");
  CellBuffer c(10, 1);
  CHECK(c.text(0, 0, "abcdef", {}, 3) == 3);
  CHECK(c.row_text(0, 0, 4) == "abc ");
  // ASCII-only mode (non-UTF-8 locale) replaces what the terminal could not show.
  CellBuffer d(5, 1);
  d.text(0, 0, "a\xE2\x86\x92" "b", {}, -1, true);
  CHECK(d.row_text(0) == "a?b  ");
  // Control characters never reach the terminal.
  CellBuffer e(3, 1);
  e.text(0, 0, "a\tb", {});
  CHECK(e.row_text(0) == "a b");
}

TEST_CASE("resize clears and negative sizes are empty", "[cell_buffer]") {
  CellBuffer b(3, 3);
  b.put(1, 1, U'#', {});
  b.resize(3, 3);
  CHECK_FALSE(b.contains("#"));
  b.resize(-2, 5);
  CHECK(b.width() == 0);
  CHECK(b.height() == 5);
  CHECK(Rect{2, 3, 4, 5}.inner() == Rect{3, 4, 2, 3});
  CHECK(Rect{2, 3, 4, 5}.contains(5, 7));
  CHECK_FALSE(Rect{2, 3, 4, 5}.contains(6, 7));
}
