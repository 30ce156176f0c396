// What the view remembers between frames (view, viewport, follow, overlays, the ':' line), and
// how input changes it. Requests for the run (step, rain, export ...) go back to the live loop.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "tui/inspect.hpp"
#include "tui/keys.hpp"
#include "tui/layout.hpp"
#include "tui/snapshot.hpp"
#include "tui/viewport.hpp"
#include "tui/views.hpp"

namespace rainslide::tui {

// Speed settings, [sim time per real second]; the last one means "as fast as it goes".
constexpr std::array<double, 15> kSpeeds{0.1, 0.2, 0.5, 1,   2,    5,    10,  20,
                                         50,  100, 200, 500, 1000, 2000, 1e300};
constexpr int kDefaultSpeedIndex = 7;  // 20 time units per second
bool is_max_speed(double speed);
std::string format_speed(double speed);  // "10x", "max"

// The ':' line: edit buffer and history (Up/Down walk it, newest last).
class CommandLine {
 public:
  void open();
  void close();
  [[nodiscard]] bool active() const { return active_; }
  [[nodiscard]] const std::u32string& text() const { return text_; }
  [[nodiscard]] int cursor() const { return cursor_; }
  [[nodiscard]] const std::vector<std::string>& history() const { return history_; }
  // Edits; returns the submitted line (UTF-8) on Enter (and closes), "" otherwise.
  // Esc closes without submitting.
  std::string feed(Key key, bool& submitted);

 private:
  bool active_ = false;
  std::u32string text_;
  int cursor_ = 0;
  std::vector<std::string> history_;
  int history_pos_ = 0;  // == history_.size(): the line being edited
  std::u32string draft_;
};

constexpr std::size_t kMaxTrack = 4000;  // points kept of the followed particle's track

struct UiState {
  View view = View::kState;
  Viewport viewport;
  int follow = -1;                            // particle id, -1: none
  std::vector<std::pair<Real, Real>> track;   // [length] world points, oldest first
  bool paused = false;
  int speed_index = kDefaultSpeedIndex;
  bool help = false;
  int help_scroll = 0;         // help rows scrolled past (a help taller than the screen)
  CommandLine command;
  std::size_t log_scroll = 0;  // log lines hidden below the pane (0: live, the newest shown)
  bool log_expanded = false;   // the big log over the map (L)
  bool lanes = false;          // two lanes on screen (the live loop sets it)
  Inspect inspect;             // the cursor and its brush (p)
  [[nodiscard]] double speed() const { return kSpeeds[static_cast<std::size_t>(speed_index)]; }
};

// Starts or stops following a particle (clears the track).
void set_follow(UiState& ui, int particle);
// Appends the followed particle's position if it moved visibly; keeps at most kMaxTrack points.
void update_track(UiState& ui, Real x, Real y);

enum class Request {
  kNone,
  kQuit,
  kStep,
  kToggleRain,
  kRainUp,       // the live loop moves the rain intensity along its ladder
  kRainDown,
  kSlopeUp,      // +1 degree
  kSlopeDown,
  kExport,
  kReload,
  kRedraw,
  kRewind,       // the live loop restores its previous ring snapshot
  kRewindEvent,  // ... the one before the last event started
  kBookmark,
  kListBookmarks,
  kNextAvalanche,  // the live loop runs to the next event, slows down, pauses at its end
  kFork,         // the live loop forks lane B with the rain switched
  kCloseLane,
  kSaveSnapshot,   // the live loop writes a snapshot file into the run's folder
  kSaveClip,       // ... an animated GIF of the last seconds of the map
  kRunLua,       // response.text holds the code
  kSpeedChanged, // the loop resets its "behind" reckoning
  kPauseChanged,
};

struct Response {
  Request request = Request::kNone;
  std::string text;  // Lua code for kRunLua, or a note for the log
};

struct InputEvent {
  Key key = 0;
  int mouse_x = -1, mouse_y = -1;  // for keys::kMouse: the clicked cell
};

// Applies an input event. The snapshot and layout are needed for mouse picking, following and
// panning. When the layout is too small, only quit (and resize) do anything.
Response handle_input(UiState& ui, const InputEvent& event, const Snapshot& snapshot,
                      const Layout& layout);

// The map transform for the current layout and viewport.
MapTransform map_transform(const UiState& ui, const Snapshot& snapshot, const Layout& layout);

}  // namespace rainslide::tui
