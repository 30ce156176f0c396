// Headless text reaches the terminal with its controls escaped, its printable text intact.
#include <catch2/catch.hpp>

#include "app/terminal_text.hpp"

using rainslide::app::escape_controls;

TEST_CASE("escape_controls: OSC 52, screen clears and C1 controls are shown, not sent") {
  // The say(): an OSC 52 clipboard write ended by BEL, then a screen clear.
  CHECK(escape_controls("\x1b]52;c;aGVsbG8=\a\x1b[2J") == "\\x1b]52;c;aGVsbG8=\\x07\\x1b[2J");
  CHECK(escape_controls("a\rb\bc\x7f") == "a\\x0db\\x08c\\x7f");
  CHECK(escape_controls(std::string("nul\0end", 7)) == "nul\\x00end");
  // C1 CSI as a raw byte and as UTF-8 U+009B.
  CHECK(escape_controls("\x9b"
                        "2J") == "\\x9b2J");
  CHECK(escape_controls("\xc2\x9b"
                        "2J") == "\\xc2\\x9b2J");
}

TEST_CASE("escape_controls: newlines, tabs and printable UTF-8 pass unchanged") {
  const std::string text =
      "t = 1\tFS 0.9\nμ_s → 0.7, ≥ 2 °C\xc2\xa0"
      "end";
  CHECK(escape_controls(text) == text);
  CHECK(escape_controls("") == "");
}

TEST_CASE("escape_controls: bytes outside valid UTF-8 are shown, each on its own") {
  CHECK(escape_controls("bad \xff\xfe here") == "bad \\xff\\xfe here");
  CHECK(escape_controls("\xe2\x86") == "\\xe2\\x86");        // a truncated arrow
  CHECK(escape_controls("\xc0\xaf") == "\\xc0\\xaf");        // overlong '/'
  CHECK(escape_controls("\xe2\x86\x92") == "\xe2\x86\x92");  // the whole arrow passes
}
