// Input handling on the UI state, without a terminal or a runner.
#include <catch2/catch.hpp>

#include "tui/log.hpp"
#include "tui/map.hpp"
#include "tui/panels.hpp"
#include "tui/ui_state.hpp"

using namespace rainslide::tui;
using rainslide::engine::ParticleStatus;

namespace {

Snapshot lattice() {
  Snapshot s;
  s.slope_length = 100;
  s.slope_width = 50;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 5; ++j) {
      s.x.push_back(10 * i + 5);
      s.y.push_back(10 * j + 5);
      s.vx.push_back(0);
      s.vy.push_back(0);
      s.water_ratio.push_back(0);
      s.saturation.push_back(0);
      s.pore_pressure_ratio.push_back(0);
      s.safety.push_back(2);
      s.infinite_slope_safety.push_back(2);
      s.static_friction.push_back(1);
      s.cohesion.push_back(0.01);
      s.status.push_back(ParticleStatus::kResting);
    }
  return s;
}

Response press(UiState& ui, Key key, const Snapshot& s, const Layout& l) {
  return handle_input(ui, InputEvent{key}, s, l);
}

void type(UiState& ui, std::string_view text, const Snapshot& s, const Layout& l) {
  for (char c : text) press(ui, static_cast<unsigned char>(c), s, l);
}

}  // namespace

TEST_CASE("pause - step and speed", "[ui]") {
  const Snapshot s = lattice();
  const Layout l = compute_layout(100, 30);
  UiState ui;
  CHECK(press(ui, ' ', s, l).request == Request::kPauseChanged);
  CHECK(ui.paused);
  CHECK(press(ui, ' ', s, l).request == Request::kPauseChanged);
  CHECK_FALSE(ui.paused);
  CHECK(press(ui, '.', s, l).request == Request::kStep);
  CHECK(ui.paused);  // a single step pauses first
  const double before = ui.speed();
  CHECK(press(ui, '+', s, l).request == Request::kSpeedChanged);
  CHECK(ui.speed() > before);
  for (int k = 0; k < 40; ++k) press(ui, '+', s, l);
  CHECK(is_max_speed(ui.speed()));
  CHECK(format_speed(ui.speed()) == "max");
  for (int k = 0; k < 40; ++k) press(ui, '-', s, l);
  CHECK(ui.speed() == kSpeeds[0]);
  CHECK(format_speed(10) == "10x");
}

TEST_CASE("the ':' line submits Lua and keeps a history", "[ui]") {
  const Snapshot s = lattice();
  const Layout l = compute_layout(100, 30);
  UiState ui;
  press(ui, ':', s, l);
  REQUIRE(ui.command.active());
  type(ui, "rain(0)", s, l);
  CHECK(ui.paused == false);  // keys typed into the line are not commands
  CHECK(ui.view == View::kState);
  const Response r = press(ui, keys::kEnter, s, l);
  CHECK(r.request == Request::kRunLua);
  CHECK(r.text == "rain(0)");
  CHECK_FALSE(ui.command.active());
  // Escape cancels without running anything.
  press(ui, ':', s, l);
  type(ui, "oops", s, l);
  CHECK(press(ui, keys::kEscape, s, l).request == Request::kNone);
  CHECK_FALSE(ui.command.active());
  // Up recalls the last line; editing in the middle.
  press(ui, ':', s, l);
  press(ui, keys::kUp, s, l);
  CHECK(encode_utf8(ui.command.text()) == "rain(0)");
  press(ui, keys::kLeft, s, l);
  press(ui, keys::kBackspace, s, l);
  type(ui, "1", s, l);
  CHECK(encode_utf8(ui.command.text()) == "rain(1)");
  press(ui, keys::kDown, s, l);  // back to the (empty) draft
  CHECK(ui.command.text().empty());
  press(ui, keys::kUp, s, l);
  CHECK(press(ui, keys::kEnter, s, l).text == "rain(0)");
  CHECK(ui.command.history().size() == 1);  // repeated lines are not stored twice
}

TEST_CASE("on the too-small screen only q does something", "[ui]") {
  const Snapshot s = lattice();
  const Layout small = compute_layout(30, 8);
  UiState ui;
  CHECK(press(ui, ' ', s, small).request == Request::kNone);
  CHECK_FALSE(ui.paused);
  CHECK(press(ui, 'v', s, small).request == Request::kNone);
  CHECK(ui.view == View::kState);
  CHECK(press(ui, 'q', s, small).request == Request::kQuit);
}

TEST_CASE("help opens with ? - closes with Esc or any key - q still quits", "[ui]") {
  const Snapshot s = lattice();
  const Layout l = compute_layout(100, 30);
  UiState ui;
  press(ui, '?', s, l);
  CHECK(ui.help);
  press(ui, keys::kEscape, s, l);
  CHECK_FALSE(ui.help);
  press(ui, keys::kF1, s, l);
  press(ui, 'v', s, l);
  CHECK_FALSE(ui.help);
  CHECK(ui.view == View::kState);  // the key only closed the overlay
  press(ui, '?', s, l);
  CHECK(press(ui, 'q', s, l).request == Request::kQuit);
}

TEST_CASE("views cycle with v / Tab and back with V", "[ui]") {
  const Snapshot s = lattice();
  const Layout l = compute_layout(100, 30);
  UiState ui;
  press(ui, 'v', s, l);
  CHECK(ui.view == View::kWater);
  press(ui, keys::kTab, s, l);
  CHECK(ui.view == View::kPorePressure);
  press(ui, 'v', s, l);
  CHECK(ui.view == View::kInfiniteSlopeSafety);
  press(ui, 'v', s, l);
  CHECK(ui.view == View::kSafety);
  for (int k = 0; k < 4; ++k) press(ui, 'V', s, l);  // back to the first ...
  CHECK(ui.view == View::kState);
  press(ui, 'V', s, l);  // ... and round to the last
  CHECK(ui.view == View::kDensity);
}

TEST_CASE("follow: f prefers a moving particle - a click picks one", "[ui]") {
  Snapshot s = lattice();
  s.status[37] = ParticleStatus::kMoving;
  s.vx[37] = 1;
  const Layout l = compute_layout(100, 30);
  UiState ui;
  const Response r = press(ui, 'f', s, l);
  CHECK(ui.follow == 37);
  CHECK(r.text == "following particle 37");
  press(ui, 'f', s, l);
  CHECK(ui.follow == -1);
  const MapTransform t = map_transform(ui, s, l);
  InputEvent click{keys::kMouse, t.col(s.x[12]), t.row(s.y[12])};
  handle_input(ui, click, s, l);
  CHECK(ui.follow == 12);
}

TEST_CASE("the track skips tiny moves and stays bounded", "[ui]") {
  UiState ui;
  set_follow(ui, 3);
  update_track(ui, 1, 1);
  update_track(ui, 1.01, 1);  // 0.01: not a visible move
  CHECK(ui.track.size() == 1);
  update_track(ui, 1.2, 1);
  CHECK(ui.track.size() == 2);
  for (int k = 0; k < 10000; ++k) update_track(ui, k * 0.1, 0);
  CHECK(ui.track.size() <= kMaxTrack);
  CHECK(ui.track.back().first == Approx(999.9));
  set_follow(ui, -1);
  CHECK(ui.track.empty());
}

TEST_CASE("zoom and pan keys change the viewport", "[ui]") {
  const Snapshot s = lattice();
  const Layout l = compute_layout(100, 30);
  UiState ui;
  press(ui, 'z', s, l);
  CHECK(ui.viewport.zoom == Approx(1.5));
  press(ui, 'l', s, l);
  CHECK(*ui.viewport.centre_x > 50);
  press(ui, '0', s, l);
  CHECK(ui.viewport.zoom == 1);
  CHECK_FALSE(ui.viewport.centre_x.has_value());
}

TEST_CASE("the log scrolls back by a page, forward, to the oldest and back to live", "[ui]") {
  Snapshot s = lattice();
  s.run.log.assign(50, LogEntry{LogEntry::Kind::kInfo, 0, "line"});
  s.run.log_older = 100;  // 150 lines kept in all
  const Layout l = compute_layout(100, 30);
  const auto page = static_cast<std::size_t>(l.log.inner().h - 1);
  REQUIRE(page >= 1);
  UiState ui;
  press(ui, keys::kPageUp, s, l);
  CHECK(ui.log_scroll == page);
  press(ui, '[', s, l);
  CHECK(ui.log_scroll == 2 * page);
  press(ui, keys::kPageDown, s, l);
  CHECK(ui.log_scroll == page);
  press(ui, ']', s, l);
  press(ui, ']', s, l);
  CHECK(ui.log_scroll == 0);  // never below live
  press(ui, keys::kHome, s, l);
  CHECK(ui.log_scroll == 149);  // the oldest line kept at the bottom of the pane
  press(ui, keys::kEnd, s, l);
  CHECK(ui.log_scroll == 0);
  // The big log pages by its own height.
  press(ui, 'L', s, l);
  CHECK(ui.log_expanded);
  press(ui, keys::kPageUp, s, l);
  CHECK(ui.log_scroll == static_cast<std::size_t>(log_overlay_rect(l).inner().h - 1));
  CHECK(ui.log_scroll > page);
  press(ui, keys::kEscape, s, l);
  CHECK_FALSE(ui.log_expanded);
}

TEST_CASE("rain intensity and slope keys ask the live loop", "[ui]") {
  const Snapshot s = lattice();
  const Layout l = compute_layout(100, 30);
  UiState ui;
  CHECK(press(ui, 'I', s, l).request == Request::kRainUp);
  CHECK(press(ui, 'i', s, l).request == Request::kRainDown);
  CHECK(press(ui, 'A', s, l).request == Request::kSlopeUp);
  CHECK(press(ui, 'a', s, l).request == Request::kSlopeDown);
}

TEST_CASE("the log is bounded in lines and in bytes, and its numbers survive the trim", "[log]") {
  LogBuffer by_lines(3);
  for (int k = 0; k < 10; ++k) by_lines.push({LogEntry::Kind::kInfo, 0, std::to_string(k)});
  CHECK(by_lines.size() == 3);
  CHECK(by_lines.first() == 7);
  CHECK(by_lines.at(9).text == "9");
  LogBuffer by_bytes(1000, 10 * 4096);
  const std::string big(4096, 'x');
  for (int k = 0; k < 1000; ++k) by_bytes.push({LogEntry::Kind::kScript, 0, big});
  CHECK(by_bytes.bytes() <= 10 * 4096);
  CHECK(by_bytes.size() == 10);
  CHECK(by_bytes.end() == 1000);
  LogBuffer one(1000, 10);  // a line longer than the bound is still kept, alone
  one.push({LogEntry::Kind::kInfo, 0, std::string(100, 'y')});
  CHECK(one.size() == 1);
}
