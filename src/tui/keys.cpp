// The key bindings, in htop/btop and media-player conventions.
#include "tui/keys.hpp"

#include <array>

namespace rainslide::tui {

namespace {
using A = Action;
namespace k = keys;
// Keys that do one thing in two directions share a help line.
constexpr std::string_view kRainHelp = "rain intensity up / down (0 .. 8 in steps, then x2)";
constexpr std::string_view kSlopeHelp = "slope angle +1 / -1 deg";
constexpr std::string_view kRewindHelp = "rewind: to the last snapshot / to before the last avalanche";
constexpr std::string_view kBookmarkHelp = "bookmark here (b1 ...) / list them; :restore(\"b1\") goes back";
constexpr std::string_view kBrushHelp = "inspect: brush bigger / smaller";
constexpr std::string_view kScrollHelp = "log: back / forward a page, oldest / newest (live)";
constexpr std::array kTable{
    KeyBinding{'q', "q", "quit (the run's files are flushed)", A::kQuit},
    KeyBinding{'?', "?", "this help", A::kHelp},
    KeyBinding{k::kF1, "F1", "this help", A::kHelp},
    KeyBinding{k::kEscape, "Esc", "close help / cancel the : line", A::kCloseOverlay},
    KeyBinding{' ', "space", "pause / resume", A::kPauseResume},
    KeyBinding{'.', ".", "single step (dt), pauses", A::kStep},
    KeyBinding{'n', "n", "single step (dt), pauses", A::kStep},
    KeyBinding{'+', "+", "faster (more sim time per second)", A::kFaster},
    KeyBinding{'=', "=", "faster (more sim time per second)", A::kFaster},
    KeyBinding{'-', "-", "slower", A::kSlower},
    KeyBinding{'r', "r", "rain on / off", A::kToggleRain},
    KeyBinding{'I', "I", kRainHelp, A::kRainUp},
    KeyBinding{'i', "i", kRainHelp, A::kRainDown},
    KeyBinding{'A', "A", kSlopeHelp, A::kSlopeUp},
    KeyBinding{'a', "a", kSlopeHelp, A::kSlopeDown},
    KeyBinding{'v', "v", "next view", A::kNextView},
    KeyBinding{k::kTab, "Tab", "next view", A::kNextView},
    KeyBinding{'V', "V", "previous view", A::kPreviousView},
    KeyBinding{k::kBackTab, "S-Tab", "previous view", A::kPreviousView},
    KeyBinding{k::kLeft, "Left", "pan left (upslope)", A::kPanLeft},
    KeyBinding{'h', "h", "pan left (upslope)", A::kPanLeft},
    KeyBinding{k::kRight, "Right", "pan right (downslope)", A::kPanRight},
    KeyBinding{'l', "l", "pan right (downslope)", A::kPanRight},
    KeyBinding{k::kUp, "Up", "pan up", A::kPanUp},
    KeyBinding{'k', "k", "pan up", A::kPanUp},
    KeyBinding{k::kDown, "Down", "pan down", A::kPanDown},
    KeyBinding{'j', "j", "pan down", A::kPanDown},
    KeyBinding{'z', "z", "zoom in", A::kZoomIn},
    KeyBinding{'Z', "Z", "zoom out", A::kZoomOut},
    KeyBinding{'0', "0", "whole slope", A::kZoomFit},
    KeyBinding{'f', "f", "follow a moving particle / stop (or click one)", A::kFollow},
    KeyBinding{'e', "e", "export data and plots now", A::kExport},
    KeyBinding{'R', "R", "reload the scenario file and restart", A::kReload},
    KeyBinding{'<', "<", kRewindHelp, A::kRewind},
    KeyBinding{',', ",", kRewindHelp, A::kRewind},
    KeyBinding{'E', "E", kRewindHelp, A::kRewindEvent},
    KeyBinding{'b', "b", kBookmarkHelp, A::kBookmark},
    KeyBinding{'B', "B", kBookmarkHelp, A::kListBookmarks},
    KeyBinding{'N', "N", "next avalanche: full speed to it, watch it at 5x, pause at its end",
               A::kNextAvalanche},
    KeyBinding{'F', "F", "fork lane B here with the rain switched (any change: :branch(fn))",
               A::kFork},
    KeyBinding{'X', "X", "close lane B (its run folder is complete)", A::kCloseLane},
    KeyBinding{'W', "W", "save the run to a snapshot file (rainslide --resume FILE goes on)",
               A::kSaveSnapshot},
    KeyBinding{'p', "p", "inspect: a cursor (arrows, hjkl, click) and its point's panel / off",
               A::kInspect},
    KeyBinding{'c', "c", "inspect: cut the brush's particles (a road cut)", A::kCut},
    KeyBinding{'m', "m", "inspect: load the brush (one particle mass more each)", A::kLoad},
    KeyBinding{'d', "d", "inspect: drain the brush (water held at 0.2 of capacity)", A::kDrain},
    KeyBinding{'g', "g", "inspect: roots on the brush (the slope's cohesion again)", A::kRoots},
    KeyBinding{'w', "w", "inspect: a wall across the brush's downslope edge", A::kWall},
    KeyBinding{'u', "u", "inspect: undo the last intervention", A::kUndo},
    KeyBinding{'H', "H", "inspect: a house (an asset at risk) on the brush", A::kAsset},
    KeyBinding{')', ")", kBrushHelp, A::kBrushBigger},
    KeyBinding{'(', "(", kBrushHelp, A::kBrushSmaller},
    KeyBinding{'G', "G", "save the last seconds of the map as a GIF into the run folder",
               A::kSaveClip},
    KeyBinding{k::kPageUp, "PgUp", kScrollHelp, A::kLogOlder},
    KeyBinding{k::kPageDown, "PgDn", kScrollHelp, A::kLogNewer},
    KeyBinding{'[', "[", kScrollHelp, A::kLogOlder},
    KeyBinding{']', "]", kScrollHelp, A::kLogNewer},
    KeyBinding{k::kHome, "Home", kScrollHelp, A::kLogOldest},
    KeyBinding{k::kEnd, "End", kScrollHelp, A::kLogLive},
    KeyBinding{'L', "L", "big log over the map / back", A::kLogExpand},
    KeyBinding{k::kCtrlL, "C-l", "redraw the screen", A::kRedraw},
    KeyBinding{':', ":", "Lua line, e.g. :rain(0)  (Up/Down: history)", A::kCommandLine},
};
}  // namespace

std::span<const KeyBinding> key_table() { return kTable; }

std::optional<Action> action_for(Key key) {
  for (const KeyBinding& b : kTable)
    if (b.key == key) return b.action;
  return std::nullopt;
}

std::vector<HelpLine> help_lines() {
  std::vector<HelpLine> out;
  for (const KeyBinding& b : kTable) {
    bool merged = false;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i].description == b.description) {
        out[i].keys.push_back(' ');
        out[i].keys.append(b.name);
        merged = true;
        break;
      }
    }
    if (merged) continue;
    out.push_back({std::string(b.name), std::string(b.description)});
  }
  return out;
}

}  // namespace rainslide::tui
