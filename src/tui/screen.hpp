// The whole screen for one frame: layout, map, panes, overlays, or the "too small" notice.
#pragma once

#include "tui/cell_buffer.hpp"
#include "tui/glyphs.hpp"
#include "tui/history.hpp"
#include "tui/layout.hpp"
#include "tui/snapshot.hpp"
#include "tui/ui_state.hpp"
#include "tui/views.hpp"

#include <string>

namespace rainslide::tui {

// Draws everything into buf (sized to the terminal); returns the layout used. Notes the
// snapshot's least infinite-slope factor of safety in the history first (History::
// note_min_safety), so the strip chart shows what the status shows.
Layout draw_screen(CellBuffer& buf, const Snapshot& snapshot, const UiState& ui, History& history,
                   const Glyphs& glyphs);

// The map box's top border: the view, the zoom and the axes (x downslope to the right, y
// across downwards), as much as fits; while a particle is followed, its line (follow_line).
std::string map_title(const UiState& ui, const Snapshot& snapshot, int box_width,
                      const Glyphs& glyphs);
// The map box's bottom border: the view's caption, or its brief form when the box is narrow.
std::string map_caption(View view, int box_width);

// Centred "terminal too small: W x H, need ..." notice; it still says how to quit.
void draw_too_small(CellBuffer& buf, const Glyphs& glyphs);

// The help overlay, generated from the key table and the view table, centred over what is
// already drawn; a help taller than the screen shows rows from `scroll` on (clamped).
void draw_help(CellBuffer& buf, const Glyphs& glyphs, int scroll = 0);
// Rows the help has on a screen this wide (long lines wrap), and how many of them it shows.
int help_row_count(int screen_width);
int help_visible_rows(int screen_width, int screen_height);

}  // namespace rainslide::tui
