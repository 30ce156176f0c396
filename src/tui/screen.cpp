// Composing a frame from the panes; the help overlay and the too-small notice.
#include "tui/screen.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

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

void draw_help(CellBuffer& buf, const Glyphs& g) {
  const auto lines = help_lines();
  std::size_t key_w = 0, desc_w = 0;
  for (const auto& l : lines) {
    key_w = std::max(key_w, l.keys.size());
    desc_w = std::max(desc_w, l.description.size());
  }
  const std::string mouse = "mouse click on the map: follow that particle";
  std::size_t view_w = 0;
  for (const auto& v : kViews) view_w = std::max(view_w, kViewNameWidth + 1 + v.caption.size());
  const int inner_w = static_cast<int>(std::max({key_w + 2 + desc_w, mouse.size(), view_w})) + 1;
  const int rows = static_cast<int>(lines.size()) + 2 + 2 + kViewCount;
  const int box_w = std::min(buf.width(), inner_w + 4);
  const int box_h = std::min(buf.height(), rows + 2);
  const Rect box{std::max(0, (buf.width() - box_w) / 2), std::max(0, (buf.height() - box_h) / 2), box_w, box_h};
  buf.fill(box, U' ', {Role::kOverlay, kNone});
  draw_box(buf, box, "keys  (Esc closes)", g);
  const Rect in = box.inner();
  int y = in.y;
  for (const auto& l : lines) {
    if (y >= in.y + in.h) break;
    buf.text(in.x + 1, y, l.keys, {Role::kTitle, kBold}, static_cast<int>(key_w), !g.unicode);
    buf.text(in.x + 1 + static_cast<int>(key_w) + 2, y, l.description, {Role::kOverlay, kNone},
             in.w - static_cast<int>(key_w) - 3, !g.unicode);
    ++y;
  }
  if (++y < in.y + in.h) buf.text(in.x + 1, y, mouse, {Role::kOverlay, kNone}, in.w - 1, !g.unicode);
  // The views with their captions, as the map's bottom border shows them.
  if (++y < in.y + in.h)
    buf.text(in.x + 1, y++, "views (v / V cycle):", {Role::kTitle, kBold}, in.w - 1, !g.unicode);
  for (const auto& v : kViews) {
    if (y >= in.y + in.h) break;
    buf.text(in.x + 1, y, v.name, {Role::kTitle, kBold}, static_cast<int>(kViewNameWidth),
             !g.unicode);
    buf.text(in.x + 1 + static_cast<int>(kViewNameWidth) + 1, y, v.caption,
             {Role::kOverlay, kNone}, in.w - static_cast<int>(kViewNameWidth) - 2, !g.unicode);
    ++y;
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
  const MapOverlay overlay{ui.follow, ui.follow >= 0 ? &ui.track : nullptr};
  draw_map(buf, t, s, ui.view, scale, overlay, g);

  draw_status(buf, layout.status, s, g);
  draw_legend(buf, layout.legend, legend(ui.view, s, scale, g, ui.follow >= 0), view_name(ui.view),
              legend_note(ui.view, s), g);
  draw_chart(buf, layout.chart, history, s, g);
  draw_log(buf, layout.log, s.run.log, g, s.run.log_older, s.run.log_newer);
  draw_footer(buf, layout.footer, ui, g);
  if (ui.log_expanded) draw_log_overlay(buf, layout, s.run, g);
  if (ui.help) draw_help(buf, g);
  return layout;
}

}  // namespace rainslide::tui
