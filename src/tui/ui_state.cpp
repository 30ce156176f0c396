// Input handling: keys through the key table, the ':' line editor, mouse picking.
#include "tui/ui_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tui/map.hpp"
#include "tui/panels.hpp"
#include "tui/screen.hpp"

namespace rainslide::tui {

bool is_max_speed(double speed) { return speed >= 1e300; }

std::string format_speed(double speed) {
  if (is_max_speed(speed)) return "max";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%gx", speed);
  return buf;
}

void CommandLine::open() {
  active_ = true;
  text_.clear();
  cursor_ = 0;
  history_pos_ = static_cast<int>(history_.size());
}

void CommandLine::close() {
  active_ = false;
  text_.clear();
  cursor_ = 0;
}

std::string CommandLine::feed(Key key, bool& submitted) {
  submitted = false;
  const int n = static_cast<int>(text_.size());
  switch (key) {
    case keys::kEscape:
      close();
      return "";
    case keys::kEnter: {
      std::string line = encode_utf8(text_);
      close();
      if (line.find_first_not_of(" \t") == std::string::npos) return "";
      if (history_.empty() || history_.back() != line) history_.push_back(line);
      submitted = true;
      return line;
    }
    case keys::kBackspace:
    case 8:
      if (cursor_ > 0) {
        text_.erase(static_cast<std::size_t>(cursor_ - 1), 1);
        --cursor_;
      } else if (text_.empty()) {
        close();  // backspace on an empty line leaves it, as in vim
      }
      return "";
    case keys::kDelete:
      if (cursor_ < n) text_.erase(static_cast<std::size_t>(cursor_), 1);
      return "";
    case keys::kLeft: cursor_ = std::max(0, cursor_ - 1); return "";
    case keys::kRight: cursor_ = std::min(n, cursor_ + 1); return "";
    case keys::kHome: cursor_ = 0; return "";
    case keys::kEnd: cursor_ = n; return "";
    case keys::kCtrlU: text_.clear(); cursor_ = 0; return "";
    case keys::kUp:
    case keys::kDown: {
      const int size = static_cast<int>(history_.size());
      if (size == 0) return "";
      if (history_pos_ == size) draft_ = text_;
      history_pos_ = std::clamp(history_pos_ + (key == keys::kUp ? -1 : 1), 0, size);
      text_ = history_pos_ == size ? draft_ : decode_utf8(history_[static_cast<std::size_t>(history_pos_)]);
      cursor_ = static_cast<int>(text_.size());
      return "";
    }
    default:
      if (key >= 0x20 && key < keys::kSpecial && key != 0x7F) {
        text_.insert(static_cast<std::size_t>(cursor_), 1, static_cast<char32_t>(key));
        ++cursor_;
      }
      return "";
  }
}

void set_follow(UiState& ui, int particle) {
  ui.follow = particle;
  ui.track.clear();
}

void update_track(UiState& ui, Real x, Real y) {
  if (!ui.track.empty()) {
    const auto& [lx, ly] = ui.track.back();
    if (std::hypot(x - lx, y - ly) < 0.05) return;
  }
  if (ui.track.size() >= kMaxTrack)
    ui.track.erase(ui.track.begin(), ui.track.begin() + static_cast<long>(kMaxTrack / 2));
  ui.track.emplace_back(x, y);
}

MapTransform map_transform(const UiState& ui, const Snapshot& s, const Layout& layout) {
  return make_transform(layout.map.inner(), s.slope_length, s.slope_width, ui.viewport,
                        s.grid_spacing);
}

namespace {

// The moving particle nearest the map centre, else any particle nearest it; -1 if none.
int choose_particle(const Snapshot& s, const MapTransform& t) {
  const Real cx = t.world_x(t.area.x + t.area.w / 2), cy = t.world_y(t.area.y + t.area.h / 2);
  int best = -1;
  bool best_moving = false;
  Real best_d2 = 0;
  for (int i = 0; i < s.size(); ++i) {
    if (!s.on_slope(i)) continue;
    const bool moving = s.status[i] == engine::ParticleStatus::kMoving;
    const Real d2 = (s.x[i] - cx) * (s.x[i] - cx) + (s.y[i] - cy) * (s.y[i] - cy);
    if (best < 0 || (moving && !best_moving) || (moving == best_moving && d2 < best_d2)) {
      best = i;
      best_moving = moving;
      best_d2 = d2;
    }
  }
  return best;
}

// Scrolls by a page of the pane on screen (lines, counting a wrapped line once), within the
// lines kept.
void scroll_log(UiState& ui, Action action, const Snapshot& s, const Layout& layout) {
  const std::size_t total = s.run.log_older + s.run.log.size() + s.run.log_newer;
  const Rect pane = ui.log_expanded ? log_overlay_rect(layout) : layout.log;
  const auto page = static_cast<std::size_t>(std::max(1, pane.inner().h - 1));
  std::size_t scroll = ui.log_scroll;
  switch (action) {
    case Action::kLogOlder: scroll += page; break;
    case Action::kLogNewer: scroll = scroll > page ? scroll - page : 0; break;
    case Action::kLogOldest: scroll = total; break;
    default: scroll = 0; break;
  }
  ui.log_scroll = std::min(scroll, total > 0 ? total - 1 : 0);
}

}  // namespace

Response handle_input(UiState& ui, const InputEvent& event, const Snapshot& s, const Layout& layout) {
  if (event.key == keys::kResize) return {Request::kRedraw, ""};
  if (layout.too_small) {  // only quitting makes sense on the "too small" screen
    if (event.key == 'q' || event.key == 'Q') return {Request::kQuit, ""};
    return {};
  }
  if (ui.command.active()) {
    bool submitted = false;
    std::string line = ui.command.feed(event.key, submitted);
    if (submitted) return {Request::kRunLua, std::move(line)};
    return {};
  }
  const MapTransform t = map_transform(ui, s, layout);
  if (event.key == keys::kMouse && ui.inspect.on) {
    if (!layout.map.contains(event.mouse_x, event.mouse_y)) return {};
    place_cursor(ui.inspect, s, t.world_x(event.mouse_x), t.world_y(event.mouse_y));
    return {};
  }
  if (event.key == keys::kMouse) {
    const auto pick = pick_particle(s, t, event.mouse_x, event.mouse_y);
    if (!pick) return {Request::kNone, layout.map.contains(event.mouse_x, event.mouse_y) ? "no particle there" : ""};
    set_follow(ui, *pick);
    return {Request::kNone, "following particle " + std::to_string(*pick)};
  }
  const auto action = action_for(event.key);
  if (!action) return {};
  if (ui.help && *action != Action::kQuit && *action != Action::kHelp) {
    // While help is open, the scroll keys move it and any other key but q closes it.
    const int page = help_visible_rows(layout.width, layout.height);
    const int last = std::max(0, help_row_count(layout.width) - page);
    switch (*action) {
      case Action::kPanDown: ui.help_scroll = std::min(ui.help_scroll + 1, last); return {};
      case Action::kPanUp: ui.help_scroll = std::max(ui.help_scroll - 1, 0); return {};
      case Action::kLogNewer: ui.help_scroll = std::min(ui.help_scroll + page, last); return {};
      case Action::kLogOlder: ui.help_scroll = std::max(ui.help_scroll - page, 0); return {};
      default: ui.help = false; return {};
    }
  }
  if (auto reply = inspect_action(ui.inspect, *action, s)) {
    if (!reply->lua.empty()) return {Request::kRunLua, std::move(reply->lua)};
    return {Request::kNone, std::move(reply->note)};
  }
  switch (*action) {
    case Action::kQuit: return {Request::kQuit, ""};
    case Action::kHelp:
      ui.help = !ui.help;
      ui.help_scroll = 0;
      return {};
    case Action::kCloseOverlay:
      ui.help = false;
      ui.log_expanded = false;
      return {};
    case Action::kPauseResume: ui.paused = !ui.paused; return {Request::kPauseChanged, ""};
    case Action::kStep: ui.paused = true; return {Request::kStep, ""};
    case Action::kFaster:
      ui.speed_index = std::min(ui.speed_index + 1, static_cast<int>(kSpeeds.size()) - 1);
      return {Request::kSpeedChanged, ""};
    case Action::kSlower:
      ui.speed_index = std::max(ui.speed_index - 1, 0);
      return {Request::kSpeedChanged, ""};
    case Action::kToggleRain: return {Request::kToggleRain, ""};
    case Action::kRainUp: return {Request::kRainUp, ""};
    case Action::kRainDown: return {Request::kRainDown, ""};
    case Action::kSlopeUp: return {Request::kSlopeUp, ""};
    case Action::kSlopeDown: return {Request::kSlopeDown, ""};
    case Action::kLogOlder:
    case Action::kLogNewer:
    case Action::kLogOldest:
    case Action::kLogLive: scroll_log(ui, *action, s, layout); return {};
    case Action::kLogExpand: ui.log_expanded = !ui.log_expanded; return {};
    case Action::kNextView: ui.view = next_view(ui.view); return {};
    case Action::kPreviousView: ui.view = previous_view(ui.view); return {};
    case Action::kPanLeft: pan(ui.viewport, t, s.slope_length, s.slope_width, -1, 0); return {};
    case Action::kPanRight: pan(ui.viewport, t, s.slope_length, s.slope_width, 1, 0); return {};
    case Action::kPanUp: pan(ui.viewport, t, s.slope_length, s.slope_width, 0, -1); return {};
    case Action::kPanDown: pan(ui.viewport, t, s.slope_length, s.slope_width, 0, 1); return {};
    case Action::kZoomIn: zoom_by(ui.viewport, 1.5); return {};
    case Action::kZoomOut: zoom_by(ui.viewport, 1 / 1.5); return {};
    case Action::kZoomFit: ui.viewport = {}; return {};
    case Action::kFollow:
      if (ui.follow >= 0) {
        set_follow(ui, -1);
        return {Request::kNone, "stopped following"};
      } else {
        const int pick = choose_particle(s, t);
        if (pick < 0) return {Request::kNone, "no particle on the slope to follow"};
        set_follow(ui, pick);
        return {Request::kNone, "following particle " + std::to_string(pick)};
      }
    case Action::kExport: return {Request::kExport, ""};
    case Action::kReload: return {Request::kReload, ""};
    case Action::kRewind: return {Request::kRewind, ""};
    case Action::kRewindEvent: return {Request::kRewindEvent, ""};
    case Action::kBookmark: return {Request::kBookmark, ""};
    case Action::kListBookmarks: return {Request::kListBookmarks, ""};
    case Action::kNextAvalanche: return {Request::kNextAvalanche, ""};
    case Action::kFork: return {Request::kFork, ""};
    case Action::kCloseLane: return {Request::kCloseLane, ""};
    case Action::kSaveSnapshot: return {Request::kSaveSnapshot, ""};
    case Action::kSaveClip: return {Request::kSaveClip, ""};
    case Action::kRedraw: return {Request::kRedraw, ""};
    case Action::kCommandLine: ui.command.open(); return {};
    default: return {};  // the inspect keys, handled above
  }
  return {};
}

}  // namespace rainslide::tui
