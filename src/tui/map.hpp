// Drawing the slope map: particles aggregated into cells, per view; the followed particle's track.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "tui/cell_buffer.hpp"
#include "tui/glyphs.hpp"
#include "tui/inspect.hpp"
#include "tui/snapshot.hpp"
#include "tui/viewport.hpp"
#include "tui/views.hpp"

namespace rainslide::tui {

// What the particles inside one map cell add up to.
struct MapCell {
  int count = 0;             // particles on the slope in the cell
  int moving = 0;
  Real max_speed = 0;        // [length/time] over the moving ones
  Real sum_vx = 0, sum_vy = 0;  // over the moving ones: the arrow's direction
  Real sum_water = 0;        // of w/m
  Real sum_saturation = 0;   // of S = w / capacity
  Real sum_pore_pressure = 0;    // of r_u
  Real min_safety = 0;           // particle FS (Eq. 2), over the resting ones (+inf if none)
  Real min_infinite_safety = 0;  // infinite-slope FS, over the resting ones (+inf if none)
  Real density = 0;          // particles per area relative to the initial lattice's
                             // 1 / spacing^2: each particle counts as its lattice site, a
                             // square of side spacing, by the share of the cell that square
                             // covers. The sites of the intact lattice tile its footprint, so
                             // every cell inside it reads 1 whatever the cell's size or offset.
};

// Aggregates the snapshot's particles into the cells of transform.area (row-major, area.w wide):
// a particle is in the cell its centre falls in (MapTransform::col, row), except for the
// density.
std::vector<MapCell> aggregate(const Snapshot& snapshot, const MapTransform& transform);

struct MapOverlay {
  int follow = -1;                              // particle id, -1: none
  const std::vector<std::pair<Real, Real>>* track = nullptr;  // world points, oldest first
  const Inspect* inspect = nullptr;  // the cursor and brush (inspect.hpp), drawn when on
};

// Draws the map into transform.area of buf.
void draw_map(CellBuffer& buf, const MapTransform& transform, const Snapshot& snapshot, View view,
              const ViewScale& scale, const MapOverlay& overlay, const Glyphs& glyphs);

// The particle on the slope nearest the centre of a map cell, if one lies within about one and a
// half cells of it (mouse picking).
std::optional<int> pick_particle(const Snapshot& snapshot, const MapTransform& transform, int col,
                                 int row);

}  // namespace rainslide::tui
