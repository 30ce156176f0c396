// The key table: conventions, no duplicates, every action reachable, help built from it.
#include <catch2/catch.hpp>

#include <set>
#include <sstream>

#include "tui/cell_buffer.hpp"
#include "tui/glyphs.hpp"
#include "tui/keys.hpp"
#include "tui/layout.hpp"
#include "tui/screen.hpp"
#include "tui/snapshot.hpp"
#include "tui/ui_state.hpp"
#include "tui/views.hpp"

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
  CellBuffer b(120, 60);  // tall enough for all of it (a shorter screen scrolls: below)
  draw_help(b, unicode_glyphs());
  for (const auto& l : help_lines()) {
    INFO(l.description);
    CHECK(b.contains(l.description));
  }
  CHECK(b.contains("Esc closes"));
}

TEST_CASE("a help taller than the screen scrolls, and every line is reachable", "[keys]") {
  const int width = 80, height = 24;
  const int page = help_visible_rows(width, height);
  const int total = help_row_count(width);
  REQUIRE(page < total);  // 80 x 24 cannot show it all at once
  std::vector<std::string> wanted;
  for (const auto& l : help_lines()) wanted.push_back(l.description);
  for (const auto& v : kViews) wanted.emplace_back(v.caption);
  std::vector<bool> seen(wanted.size(), false);
  // Each line must be found whole: a wrapped one across its rows, so join the screens' rows.
  std::string text;
  for (int scroll = 0; scroll < total; scroll += page) {
    CellBuffer b(width, height);
    draw_help(b, unicode_glyphs(), scroll);
    CHECK(b.contains("of " + std::to_string(total)));
    for (int y = 1; y + 1 < height; ++y) {
      std::string row = b.row_text(y);
      // The text between the key column and the right border, with its padding trimmed.
      const auto bar = row.rfind("\u2502");
      if (bar != std::string::npos) row = row.substr(0, bar);
      text += row.substr(0, row.find_last_not_of(' ') + 1) + "\n";
    }
  }
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    // Words in order, each row's continuation after the key column's spaces.
    // (within a few rows of where the line starts, so unrelated rows cannot complete it).
    std::istringstream words(wanted[k]);
    std::string first;
    words >> first;
    for (std::size_t start = text.find(first); start != std::string::npos && !seen[k];
         start = text.find(first, start + 1)) {
      std::size_t at = start + first.size();
      bool ok = true;
      std::istringstream rest(wanted[k].substr(wanted[k].find(first) + first.size()));
      for (std::string word; ok && rest >> word;) {
        at = text.find(word, at);
        ok = at != std::string::npos && at - start < 2 * wanted[k].size() + 4 * 80;
        if (ok) at += word.size();
      }
      seen[k] = ok;
    }
  }
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    INFO(wanted[k]);
    CHECK(seen[k]);
  }
}

TEST_CASE("while help is open, j / PgDn scroll it and other keys close it", "[keys]") {
  UiState ui;
  Snapshot s;
  const Layout layout = compute_layout(80, 24);
  handle_input(ui, {'?'}, s, layout);
  REQUIRE(ui.help);
  handle_input(ui, {'j'}, s, layout);
  CHECK(ui.help_scroll == 1);
  handle_input(ui, {keys::kPageDown}, s, layout);
  const int page = help_visible_rows(80, 24), last = help_row_count(80) - page;
  CHECK(ui.help_scroll == std::min(1 + page, last));
  for (int k = 0; k < 100; ++k) handle_input(ui, {keys::kPageDown}, s, layout);
  CHECK(ui.help_scroll == last);  // stops at the last page
  CHECK(ui.help);
  handle_input(ui, {'v'}, s, layout);
  CHECK_FALSE(ui.help);
}
