// Two lanes of one run side by side (or one above the other): each slope with its own status
// line, the strip chart overlaying both, one merged log.
#pragma once

#include <string>

#include "tui/cell_buffer.hpp"
#include "tui/glyphs.hpp"
#include "tui/history.hpp"
#include "tui/layout.hpp"
#include "tui/snapshot.hpp"
#include "tui/ui_state.hpp"

namespace rainslide::tui {

// From this width on the lanes' maps stand side by side; below it, one above the other.
constexpr int kLanesSideBySideWidth = 120;

struct LaneLayout {
  // header, chart, log and footer as in the one-lane layout; map is lane A's (input handling
  // picks particles there); status and legend are empty: each lane's status is its map's
  // bottom line, and the legend is one key away (?).
  Layout base;
  Rect map_b;
  bool side_by_side = false;
};
LaneLayout compute_lane_layout(int width, int height);

struct LaneView {
  char tag = 'A';
  std::string label;   // what this lane is: "as it was", "rain(0) from t = 20" ...
  const Snapshot* snapshot = nullptr;
  History* history = nullptr;
};

// One line of a lane's state for its map's bottom border: clock, rain, events, movers, left,
// least FS (shortened to fit width).
std::string lane_status(const Snapshot& snapshot, int width);

// The lanes' strip chart: lane A as bars, lane B as a marker on the same scale, per row.
void draw_lane_chart(CellBuffer& buf, const Rect& box, const History& a, const History& b,
                     const Snapshot& s, const Glyphs& g);

// The whole two-lane screen; the header, log, footer and overlays come from lane A's snapshot
// (its RunInfo holds the merged log). Returns the layout used.
LaneLayout draw_lane_screen(CellBuffer& buf, const LaneView& a, const LaneView& b, const UiState& ui,
                            const Glyphs& g);

}  // namespace rainslide::tui
