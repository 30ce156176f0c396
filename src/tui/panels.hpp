// The panes around the map: boxes, header, status, legend, strip chart, log, footer.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tui/cell_buffer.hpp"
#include "tui/glyphs.hpp"
#include "tui/history.hpp"
#include "tui/layout.hpp"
#include "tui/snapshot.hpp"
#include "tui/ui_state.hpp"
#include "tui/views.hpp"

namespace rainslide::tui {

// A frame with a title in its top border (and optional text in the bottom border).
void draw_box(CellBuffer& buf, const Rect& rect, std::string_view title, const Glyphs& glyphs,
              std::string_view footer = {});

void draw_header(CellBuffer& buf, const Rect& rect, const Snapshot& snapshot, const UiState& ui,
                 const Glyphs& glyphs);

// The status lines, label then value, in the order shown. When the box has fewer rows than
// lines, the lines of the largest rank go first; when a value does not fit beside its label,
// its short form stands in.
struct StatusLine {
  std::string label, value;
  Style style;              // of the value
  std::string short_value;  // for narrow boxes; "" = value
  int rank = 0;             // 0 = the most important; unique
};
constexpr int kStatusLabelWidth = 13;  // columns before the values
std::vector<StatusLine> status_lines(const Snapshot& snapshot);
// The bottom border of the status box: what "eff." means.
constexpr std::string_view kStatusNote = "eff. mu = mu f (1 - r_u)";
void draw_status(CellBuffer& buf, const Rect& box, const Snapshot& snapshot, const Glyphs& glyphs);

// The note goes into the bottom border (legend_note).
void draw_legend(CellBuffer& buf, const Rect& box, const std::vector<LegendEntry>& entries,
                 std::string_view view_title, std::string_view note, const Glyphs& glyphs);

// Kinetic energy and particles moving as bar charts, linear from 0 to the maximum shown in the
// title; below them, two rows of the slope's least infinite-slope factor of safety on a fixed
// scale from kChartSafetyLow to kChartSafetyHigh: the upper row ("FS>1") holds the part above
// 1, so it empties as the least FS reaches 1 and a bar that stays in the lower row ("<1") is
// below 1.
constexpr double kChartSafetyLow = 0.5, kChartSafetyHigh = 1.5;
void draw_chart(CellBuffer& buf, const Rect& box, const History& history, const Snapshot& snapshot,
                const Glyphs& glyphs);

// Word-wraps text to `width` cells; continuation lines are indented by `indent`. Newlines in
// the text start new lines.
std::vector<std::string> wrap_text(std::string_view text, int width, int indent);

// The log pane: the newest of `log` at the bottom. When scrolled back (newer > 0) the borders
// say how many lines are above (older: kept but not in `log`) and below.
void draw_log(CellBuffer& buf, const Rect& box, const std::vector<LogEntry>& log, const Glyphs& glyphs,
              std::size_t older = 0, std::size_t newer = 0);
// The big log (L): everything between the header and the footer.
Rect log_overlay_rect(const Layout& layout);
void draw_log_overlay(CellBuffer& buf, const Layout& layout, const RunInfo& run, const Glyphs& glyphs);

// Key hints, or the ':' line with its cursor.
void draw_footer(CellBuffer& buf, const Rect& rect, const UiState& ui, const Glyphs& glyphs);

// One line about the followed particle, most telling first (the map's border clips the rest):
// "#12 at rest FS 1.31, inf-slope FS 0.97 S 1.00 r_u 0.31 (3.1, 4.5)"; a moving particle
// shows its speed and "FS moving" instead of factors of safety that would read as "holds".
std::string follow_line(const Snapshot& snapshot, int particle);

// A clock value with enough decimals for the time step (dt = 0.01 -> 2 decimals).
std::string format_clock(double time, double dt);

}  // namespace rainslide::tui
