// The key table: one row per key (code, name, description, action). Dispatch and help both read it.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rainslide::tui {

// Keys as the view sees them: Unicode code points for characters, control codes as themselves
// (Tab 9, Enter 10, Ctrl-L 12, Esc 27, Backspace 127), and the values below for the rest.
// The curses backend translates its KEY_* codes into these.
using Key = int;
namespace keys {
constexpr Key kTab = 9, kEnter = 10, kCtrlL = 12, kCtrlU = 21, kEscape = 27, kBackspace = 127;
constexpr Key kSpecial = 0x110000;  // above every code point
constexpr Key kUp = kSpecial + 1, kDown = kSpecial + 2, kLeft = kSpecial + 3, kRight = kSpecial + 4;
constexpr Key kF1 = kSpecial + 5, kBackTab = kSpecial + 6, kResize = kSpecial + 7;
constexpr Key kMouse = kSpecial + 8, kHome = kSpecial + 9, kEnd = kSpecial + 10;
constexpr Key kDelete = kSpecial + 11, kPageUp = kSpecial + 12, kPageDown = kSpecial + 13;
}  // namespace keys

enum class Action {
  kQuit,
  kHelp,
  kCloseOverlay,
  kPauseResume,
  kStep,
  kFaster,
  kSlower,
  kToggleRain,
  kRainUp,
  kRainDown,
  kSlopeUp,
  kSlopeDown,
  kLogOlder,
  kLogNewer,
  kLogOldest,
  kLogLive,
  kLogExpand,
  kNextView,
  kPreviousView,
  kPanLeft,
  kPanRight,
  kPanUp,
  kPanDown,
  kZoomIn,
  kZoomOut,
  kZoomFit,
  kFollow,
  kExport,
  kReload,
  kRewind,        // back to the previous automatic snapshot
  kRewindEvent,   // back to just before the last avalanche started
  kBookmark,
  kListBookmarks,
  kNextAvalanche,  // full speed to the next event, watch it, pause at its end
  kFork,           // fork lane B here with the rain switched (on -> off, off -> on)
  kCloseLane,      // end lane B (its folder stays complete)
  kSaveSnapshot,   // a snapshot file of the run now (--resume FILE goes on from there)
  kInspect,        // inspect mode: a cursor and the panel for its point (tui/inspect.hpp)
  kCut,            // interventions on the cursor's brush (inspect mode)
  kLoad,
  kDrain,
  kRoots,
  kWall,
  kUndo,           // take back the last intervention
  kAsset,          // place a house on the brush
  kBrushBigger,
  kBrushSmaller,
  kSaveClip,       // the last seconds of the map as an animated GIF into the run's folder
  kRedraw,
  kCommandLine,
};

struct KeyBinding {
  Key key;
  std::string_view name;         // as shown in the help, e.g. "space"
  std::string_view description;  // what the action does
  Action action;
};

std::span<const KeyBinding> key_table();
std::optional<Action> action_for(Key key);

// Help text generated from the table: one line per description, its keys joined ("? F1";
// "I i" for the two directions of the rain intensity).
struct HelpLine {
  std::string keys;
  std::string description;
};
std::vector<HelpLine> help_lines();

}  // namespace rainslide::tui
