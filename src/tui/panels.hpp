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
// The mean of the quenched friction factor f over the surface cells of the sloped ground (x
// before the toe): the field's, so it does not move when particles leave.
Real slope_friction_factor(const Snapshot& snapshot);
// The effective coefficient of the status panel and the strip chart: coefficient x
// slope_friction_factor x (1 - mean r_u) under effective stress (the particles' mean r_u).
Real status_friction(const Snapshot& snapshot, Real coefficient);
// The bottom border of the status box: what "eff." means.
constexpr std::string_view kStatusNote = "eff. mu = mu f (1 - r_u)";
void draw_status(CellBuffer& buf, const Rect& box, const Snapshot& snapshot, const Glyphs& glyphs);

// The note goes into the bottom border (legend_note). When the entries outnumber the rows, the
// headings are left out and the glyphs fill two columns with their brief texts.
void draw_legend(CellBuffer& buf, const Rect& box, const std::vector<LegendEntry>& entries,
                 std::string_view view_title, std::string_view note, const Glyphs& glyphs);

// The strip chart, one column per stretch of the run (dynamics clock), top to bottom: kinetic
// energy and particles moving, linear from 0 to the maximum shown in the title; rain intensity
// I, total water and the effective static friction (status_friction), each linear from 0 to its
// largest value in the run; then two rows of the slope's least infinite-slope factor of safety
// on a fixed scale from kChartSafetyLow to kChartSafetyHigh: the upper row ("FS>1") holds the
// part above 1, so it empties as the least FS reaches 1 and a bar that stays in the lower row
// ("<1") is below 1.
constexpr double kChartSafetyLow = 0.5, kChartSafetyHigh = 1.5;
// Which rows a chart of `inner_height` rows shows. The priority when rows are short: the two FS
// rows, the movers and one KE row (4 rows, the least a chart has), then rain, water, friction
// in that order; rows left over widen the KE chart.
struct ChartRows {
  int kinetic_energy = 1;
  bool rain = true, water = true, friction = true;
};
ChartRows chart_rows(int inner_height);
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
// shows its speed and "mu_d governs (no static FS)": dynamic friction holds it back, and a
// static factor of safety, which only decides when a resting particle starts, would read as
// "holds" or "fails" for a particle already sliding.
std::string follow_line(const Snapshot& snapshot, int particle);

// A clock value with enough decimals for the time step (dt = 0.01 -> 2 decimals).
std::string format_clock(double time, double dt);

}  // namespace rainslide::tui
