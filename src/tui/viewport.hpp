// Which part of the slope the map shows: centre and zoom, and the world <-> cell transform.
#pragma once

#include <optional>

#include "tui/cell_buffer.hpp"

namespace rainslide::tui {

using Real = double;

// A terminal cell is about twice as tall as it is wide; the map keeps the slope's proportions.
constexpr Real kCellAspect = 2.0;
constexpr Real kMinZoom = 1.0;   // 1: the whole domain fits the map area
constexpr Real kMaxZoom = 32.0;

struct Viewport {
  std::optional<Real> centre_x, centre_y;  // [length] world centre; unset: domain centre
  Real zoom = 1;                           // >= 1; 2 shows half the extent along each axis
};

// Maps world (x downslope, y across) to map cells: x grows to the right, y downwards.
struct MapTransform {
  Rect area;              // the map's cells on screen
  Real x0 = 0, y0 = 0;    // [length] world coordinates of the area's top-left corner
  Real per_col = 1;       // [length] world extent of one column
  Real per_row = 2;       // [length] world extent of one row (= per_col * kCellAspect)

  // Screen cell of a world point (may lie outside area).
  [[nodiscard]] int col(Real x) const;
  [[nodiscard]] int row(Real y) const;
  // World coordinates of the centre of a screen cell.
  [[nodiscard]] Real world_x(int col) const;
  [[nodiscard]] Real world_y(int row) const;
};

// The transform for a domain [0, length) x [0, width) shown in `area` through `viewport`.
MapTransform make_transform(const Rect& area, Real length, Real width, const Viewport& viewport);

// Viewport changes. Pans move by a fraction of the visible extent; the centre stays inside the
// domain. Zoom is kept in [kMinZoom, kMaxZoom].
void pan(Viewport& viewport, const MapTransform& transform, Real length, Real width, int dx,
         int dy);
void zoom_by(Viewport& viewport, Real factor);
void centre_on(Viewport& viewport, Real x, Real y);

}  // namespace rainslide::tui
