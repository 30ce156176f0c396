// Inspect and intervene: a cursor on the map with a brush, the panel for the point under it, and
// the Lua lines its intervention keys send (so the run journals them as any ':' line).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/interventions.hpp"
#include "tui/cell_buffer.hpp"
#include "tui/glyphs.hpp"
#include "tui/keys.hpp"
#include "tui/snapshot.hpp"
#include "tui/viewport.hpp"

namespace rainslide::tui {

constexpr std::size_t kFsHistory = 64;  // points of the cursor cell's FS kept for the sparkline
constexpr Real kMinBrush = 1, kMaxBrush = 32;  // [length] brush side

struct Inspect {
  bool on = false;        // inspect mode: arrows move the cursor, the panel shows its point
  Real x = -1, y = -1;    // [length] the cursor; < 0: not placed yet (the slope's middle)
  Real brush = 2;         // [length] side of the square region the interventions act on
  int houses = 0;         // assets placed from the keys ("house 1", ...)
  // The factor of safety of the particle under the cursor, one point per step drawn: a cache of
  // the view, filled while drawing (mutable, as the frame reads the UI state as const).
  mutable std::vector<Real> fs_history;
  mutable std::int64_t history_step = -1;
  mutable int history_particle = -1;
};

// Inspect mode on (the cursor placed at the slope's middle the first time) or off.
void toggle_inspect(Inspect& inspect, const Snapshot& snapshot);
// Moves the cursor by (dx, dy) surface cells, kept on the slope; the history starts again.
void move_cursor(Inspect& inspect, const Snapshot& snapshot, int dx, int dy);
// Puts the cursor at a world point (a mouse click).
void place_cursor(Inspect& inspect, const Snapshot& snapshot, Real x, Real y);
// The brush region around the cursor, cut to the slope.
engine::Region brush_region(const Inspect& inspect, const Snapshot& snapshot);

// The Lua line an intervention key sends for the brush: "cut { x = 3, y = 4, w = 2, h = 2 }"
// (numbers as %.17g, so the journal holds exactly these values); a wall is the line across the
// brush at its downslope edge; load adds one dry particle mass, roots the slope's cohesion
// again, a drain holds the water at 0.2 of capacity.
std::string intervention_line(engine::InterventionKind kind, const Inspect& inspect,
                              const Snapshot& snapshot);
// "asset { name = "house 1", ... }" for the brush.
std::string asset_line(Inspect& inspect, const Snapshot& snapshot);

// What an inspect key asks of the run: a Lua line to run (journaled as a ':' line) or a note.
struct InspectReply {
  std::string lua;
  std::string note;
};
// The keys of inspect mode: p toggles it; in it, the pan actions move the cursor, the
// intervention keys send their line, the brush keys resize it. Outside it the intervention
// keys only say how to start. nullopt: not an inspect key (the caller handles it).
std::optional<InspectReply> inspect_action(Inspect& inspect, Action action, const Snapshot& snapshot);

// The particle on the slope nearest to (x, y) within one grid spacing; -1 when none.
int particle_at(const Snapshot& snapshot, Real x, Real y);
// Adds the cursor particle's FS to the history once per step.
void note_inspect(const Inspect& inspect, const Snapshot& snapshot);

struct InspectLine {
  std::string label, value;
};
// The panel's lines: the ground (friction, cohesion, slope), the water (saturation, r_u), the
// particle's force balance (driving, resisting, FS, infinite-slope FS), what is placed there.
std::vector<InspectLine> inspect_lines(const Inspect& inspect, const Snapshot& snapshot);
// The sparkline of the history, `width` cells, on the scale 0 .. 2 (1 at mid height).
std::u32string fs_sparkline(const std::vector<Real>& history, int width, const Glyphs& glyphs);
void draw_inspect(CellBuffer& buf, const Rect& box, const Inspect& inspect, const Snapshot& snapshot,
                  const Glyphs& glyphs);
// Walls, assets and (in inspect mode) the brush over the map.
void draw_hillside(CellBuffer& buf, const MapTransform& transform, const Snapshot& snapshot,
                   const Inspect* inspect, const Glyphs& glyphs);

}  // namespace rainslide::tui
