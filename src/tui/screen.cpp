// Composing a frame from the panes; the help overlay and the too-small notice.
#include "tui/screen.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "tui/keys.hpp"
#include "tui/map.hpp"
#include "tui/panels.hpp"
#include "tui/views.hpp"

namespace rainslide::tui {

namespace {
constexpr std::size_t kViewNameWidth = 21;  // the longest view name, "static friction field"
}  // namespace

void draw_too_small(CellBuffer& buf, const Glyphs& g) {
  buf.clear();
  const int w = buf.width(), h = buf.height();
  const std::string lines[] = {
      "terminal too small: " + std::to_string(w) + " x " + std::to_string(h),
      "need " + std::to_string(kMinWidth) + " x " + std::to_string(kMinHeight),
      "q quits",
  };
  const int n = 3;
  const int top = std::max(0, (h - n) / 2);
  for (int k = 0; k < n; ++k) {
    const int len = static_cast<int>(lines[k].size());
    const Style style = k == 0 ? Style{Role::kWarn, kBold} : Style{Role::kDefault, kNone};
    buf.text(std::max(0, (w - len) / 2), top + k, lines[k], style, w, !g.unicode);
  }
}

namespace {

// One row of the help: keys and what they do (a continuation row has no keys), a heading, a
// plain line or a gap.
struct HelpRow {
  std::string keys;
  std::string text;
  enum class Kind { kKeys, kHeading, kPlain } kind = Kind::kPlain;
};

std::size_t key_column_width() {
  std::size_t w = kViewNameWidth;
  for (const auto& l : help_lines()) w = std::max(w, l.keys.size());
  return w;
}

// Splits text at spaces into pieces of at most width characters (ASCII text: bytes).
std::vector<std::string> wrap(const std::string& text, std::size_t width) {
  std::vector<std::string> pieces;
  std::string rest = text;
  while (rest.size() > width && width > 8) {
    std::size_t cut = rest.rfind(' ', width);
    if (cut == std::string::npos || cut < width / 2) cut = width;
    pieces.push_back(rest.substr(0, cut));
    rest = rest.substr(std::min(rest.size(), cut + (rest[cut] == ' ' ? 1 : 0)));
  }
  pieces.push_back(rest);
  return pieces;
}

// The help's rows for a screen this wide: descriptions that do not fit wrap onto more rows.
std::vector<HelpRow> help_rows(int screen_width) {
  const std::size_t key_w = key_column_width();
  // box: border + space on the left, keys, two spaces, text, border on the right.
  const std::size_t text_w =
      static_cast<std::size_t>(std::max(10, screen_width - 4 - static_cast<int>(key_w) - 2));
  std::vector<HelpRow> rows;
  const auto add = [&](const std::string& keys, const std::string& text) {
    const auto pieces = wrap(text, text_w);
    for (std::size_t k = 0; k < pieces.size(); ++k)
      rows.push_back({k == 0 ? keys : "", pieces[k], HelpRow::Kind::kKeys});
  };
  for (const auto& l : help_lines()) add(l.keys, l.description);
  rows.push_back({});
  rows.push_back({"", "mouse click on the map: follow that particle", HelpRow::Kind::kPlain});
  rows.push_back({});
  rows.push_back({"", "views (v / V cycle):", HelpRow::Kind::kHeading});
  for (const auto& v : kViews) add(std::string(v.name), std::string(v.caption));
  return rows;
}

}  // namespace

int help_row_count(int screen_width) { return static_cast<int>(help_rows(screen_width).size()); }

int help_visible_rows(int screen_width, int screen_height) {
  return std::max(1, std::min(screen_height, help_row_count(screen_width) + 2) - 2);
}

void draw_help(CellBuffer& buf, const Glyphs& g, int scroll) {
  const auto rows = help_rows(buf.width());
  const std::size_t key_w = key_column_width();
  std::size_t inner = 0;
  for (const auto& r : rows)
    inner = std::max(inner, r.kind == HelpRow::Kind::kKeys ? key_w + 2 + r.text.size() : r.text.size());
  const int total = static_cast<int>(rows.size());
  const int box_w = std::min(buf.width(), static_cast<int>(inner) + 4);
  const int box_h = std::min(buf.height(), total + 2);
  const int visible = box_h - 2;
  const int first = std::clamp(scroll, 0, std::max(0, total - visible));
  const Rect box{std::max(0, (buf.width() - box_w) / 2), std::max(0, (buf.height() - box_h) / 2), box_w, box_h};
  buf.fill(box, U' ', {Role::kOverlay, kNone});
  // A help taller than the screen scrolls, and its border says there is more.
  std::string title = "keys  (Esc closes)";
  if (visible < total)
    title = "help " + std::to_string(first + 1) + "-" + std::to_string(first + visible) + " of " +
            std::to_string(total) + "  (PgDn/PgUp, j/k scroll; Esc closes)";
  draw_box(buf, box, title, g);
  const Rect in = box.inner();
  for (int k = 0; k < visible && first + k < total; ++k) {
    const HelpRow& r = rows[static_cast<std::size_t>(first + k)];
    const int y = in.y + k;
    if (r.kind != HelpRow::Kind::kKeys) {
      const Style style = r.kind == HelpRow::Kind::kHeading ? Style{Role::kTitle, kBold}
                                                              : Style{Role::kOverlay, kNone};
      buf.text(in.x + 1, y, r.text, style, in.w - 1, !g.unicode);
      continue;
    }
    buf.text(in.x + 1, y, r.keys, {Role::kTitle, kBold}, static_cast<int>(key_w), !g.unicode);
    buf.text(in.x + 1 + static_cast<int>(key_w) + 2, y, r.text, {Role::kOverlay, kNone},
             in.w - static_cast<int>(key_w) - 3, !g.unicode);
  }
}

std::string map_title(const UiState& ui, const Snapshot& s, int box_width, const Glyphs& g) {
  if (ui.follow >= 0) return follow_line(s, ui.follow);
  char zoom[32];
  std::snprintf(zoom, sizeof zoom, "zoom %.2gx", ui.viewport.zoom);
  const std::string name(view_name(ui.view));
  const std::string axes = g.unicode ? "x → y ↓" : "x -> y v";
  // The longest that fits the border (box width - 4, title padded by a space each side).
  std::string title;
  for (const std::string& candidate : {"slope: " + name + "  (" + zoom + ")  " + axes,
                                       name + "  " + zoom + "  " + axes, name + "  " + axes,
                                       name}) {
    title = candidate;
    if (static_cast<int>(decode_utf8(title).size()) + 2 <= box_width - 4) break;
  }
  return title;
}

std::string map_caption(View view, int box_width) {
  const ViewInfo& v = view_info(view);
  return std::string(static_cast<int>(v.caption.size()) + 2 <= box_width - 4 ? v.caption
                                                                             : v.brief);
}

Layout draw_screen(CellBuffer& buf, const Snapshot& s, const UiState& ui, History& history,
                   const Glyphs& g) {
  history.note_min_safety(s.slope.min_factor_of_safety);
  history.note_friction(status_friction(s, s.static_friction_base));
  const Layout layout = compute_layout(buf.width(), buf.height());
  if (layout.too_small) {
    draw_too_small(buf, g);
    return layout;
  }
  buf.clear();
  draw_header(buf, layout.header, s, ui, g);

  const MapTransform t = map_transform(ui, s, layout);
  const ViewScale scale = view_scale(ui.view, s);
  draw_box(buf, layout.map, map_title(ui, s, layout.map.w, g), g,
           map_caption(ui.view, layout.map.w));
  const MapOverlay overlay{ui.follow, ui.follow >= 0 ? &ui.track : nullptr, &ui.inspect};
  draw_map(buf, t, s, ui.view, scale, overlay, g);

  draw_status(buf, layout.status, s, g);
  if (ui.inspect.on) {  // the point under the cursor takes the legend's place
    note_inspect(ui.inspect, s);
    draw_inspect(buf, layout.legend, ui.inspect, s, g);
  } else {
    draw_legend(buf, layout.legend, legend(ui.view, s, scale, g, ui.follow >= 0),
                view_name(ui.view), legend_note(ui.view, s), g);
  }
  draw_chart(buf, layout.chart, history, s, g);
  draw_log(buf, layout.log, s.run.log, g, s.run.log_older, s.run.log_newer);
  draw_footer(buf, layout.footer, ui, g);
  if (ui.log_expanded) draw_log_overlay(buf, layout, s.run, g);
  if (ui.help) draw_help(buf, g, ui.help_scroll);
  return layout;
}

}  // namespace rainslide::tui
