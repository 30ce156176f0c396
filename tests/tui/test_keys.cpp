// The key table: conventions, no duplicates, every action reachable, help built from it.
#include <catch2/catch.hpp>

#include <set>

#include "tui/cell_buffer.hpp"
#include "tui/glyphs.hpp"
#include "tui/keys.hpp"
#include "tui/screen.hpp"

using namespace rainslide::tui;

TEST_CASE("no key is bound twice", "[keys]") {
  std::set<Key> seen;
  for (const KeyBinding& b : key_table()) {
    INFO("key " << b.name);
    CHECK(seen.insert(b.key).second);
    CHECK_FALSE(b.description.empty());
  }
}

TEST_CASE("every action has a key", "[keys]") {
  for (int a = 0; a <= static_cast<int>(Action::kCommandLine); ++a) {
    bool bound = false;
    for (const KeyBinding& b : key_table()) bound = bound || static_cast<int>(b.action) == a;
    INFO("action " << a);
    CHECK(bound);
  }
}

TEST_CASE("htop / btop / media-player conventions", "[keys]") {
  CHECK(action_for('q') == Action::kQuit);
  CHECK(action_for(keys::kEscape) == Action::kCloseOverlay);  // Esc never quits
  CHECK(action_for('?') == Action::kHelp);
  CHECK(action_for(keys::kF1) == Action::kHelp);
  CHECK(action_for(' ') == Action::kPauseResume);
  CHECK(action_for('.') == Action::kStep);
  CHECK(action_for('n') == Action::kStep);
  CHECK(action_for('+') == Action::kFaster);
  CHECK(action_for('-') == Action::kSlower);
  CHECK(action_for('r') == Action::kToggleRain);
  CHECK(action_for('v') == Action::kNextView);
  CHECK(action_for(keys::kTab) == Action::kNextView);
  CHECK(action_for(keys::kLeft) == Action::kPanLeft);
  CHECK(action_for('h') == Action::kPanLeft);
  CHECK(action_for('j') == Action::kPanDown);
  CHECK(action_for('k') == Action::kPanUp);
  CHECK(action_for('l') == Action::kPanRight);
  CHECK(action_for('z') == Action::kZoomIn);
  CHECK(action_for('Z') == Action::kZoomOut);
  CHECK(action_for('f') == Action::kFollow);
  CHECK(action_for('e') == Action::kExport);
  CHECK(action_for('R') == Action::kReload);
  CHECK(action_for(12) == Action::kRedraw);  // Ctrl-L
  CHECK(action_for(':') == Action::kCommandLine);
  CHECK_FALSE(action_for('x').has_value());
}

TEST_CASE("help lines: one per description - keys merged", "[keys]") {
  const auto lines = help_lines();
  std::set<std::string_view> descriptions;
  for (const KeyBinding& b : key_table()) descriptions.insert(b.description);
  CHECK(lines.size() == descriptions.size());
  std::set<std::string> keys;
  for (const auto& l : lines) keys.insert(l.keys);
  CHECK(keys.count("? F1") == 1);
  CHECK(keys.count("I i") == 1);  // both directions of the rain on one line
  CHECK(keys.count("A a") == 1);
  CHECK(keys.count("PgUp PgDn [ ] Home End") == 1);
}

TEST_CASE("rain intensity, slope angle and log keys", "[keys]") {
  CHECK(action_for('I') == Action::kRainUp);
  CHECK(action_for('i') == Action::kRainDown);
  CHECK(action_for('A') == Action::kSlopeUp);
  CHECK(action_for('a') == Action::kSlopeDown);
  CHECK(action_for(keys::kPageUp) == Action::kLogOlder);
  CHECK(action_for(keys::kPageDown) == Action::kLogNewer);
  CHECK(action_for(keys::kEnd) == Action::kLogLive);
  CHECK(action_for('L') == Action::kLogExpand);
}

TEST_CASE("the help overlay shows every line of the table", "[keys]") {
  CellBuffer b(100, 30);
  draw_help(b, unicode_glyphs());
  for (const auto& l : help_lines()) {
    INFO(l.description);
    CHECK(b.contains(l.description));
  }
  CHECK(b.contains("Esc closes"));
}
