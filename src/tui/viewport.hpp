// Which part of the slope the map shows: centre and zoom, and the world <-> cell transform.
#pragma once

#include <cmath>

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

  // Screen cell of a world point (may lie outside area). A point on a cell boundary (to within
  // rounding) goes to the cell after it, every time: lattice sites on boundaries (zoomed in) then
  // fall in a regular pattern, never one that depends on the last bit of a product.
  // (Here, not in the .cpp: the map calls them for every particle of every frame.)
  [[nodiscard]] int col(Real x) const {
    return area.x + static_cast<int>(std::floor((x - x0) / per_col + kBoundaryTie));
  }
  [[nodiscard]] int row(Real y) const {
    return area.y + static_cast<int>(std::floor((y - y0) / per_row + kBoundaryTie));
  }
  // Far above the rounding of (x - x0) / per_col (~1e-14 for cells of a 1e4-wide domain), far
  // below a cell.
  static constexpr Real kBoundaryTie = 1e-9;
  // World coordinates of the centre of a screen cell.
  [[nodiscard]] Real world_x(int col) const;
  [[nodiscard]] Real world_y(int row) const;
};

// The transform for a domain [0, length) x [0, width) shown in `area` through `viewport`.
//
// With a lattice spacing (> 0; the initial grid's, whose sites sit at (i + 1/2) spacing), a
// column at zoom 1 covers a whole number n of spacings and a row 2n (the smallest n that fits
// the domain), so every map cell over the intact lattice holds the same number of particles: a
// width that is not a multiple of the spacing would leave some cells one column of particles
// short (empty columns, stripes, read as cracks). The domain then fills at most the area and is
// centred. Zoomed in, a column covers spacing n / zoom, and a row twice that, except that a
// cell narrower than the spacing along an axis is narrowed to spacing / k (lattice_fraction),
// so that a site falls every k cells: the lattice as it is, with regular gaps, rather than a
// gap every few cells that reads as a crack (the aspect may then fall to 1.5). The cell grid is anchored at world 0
// (x0 and y0 are whole multiples of the cell size), so panning never changes which cell a site
// falls in.
MapTransform make_transform(const Rect& area, Real length, Real width, const Viewport& viewport,
                            Real spacing = 0);
// A cell size along one axis: as given when at least the spacing, else spacing / k with the
// smallest whole k that makes it no wider than given.
Real lattice_fraction(Real cell, Real spacing);
// The spacings per column at zoom 1 (n of make_transform): ceil(fit / spacing), >= 1.
Real whole_spacings(Real fit, Real spacing);

// Viewport changes. Pans move by a fraction of the visible extent; the centre stays inside the
// domain. Zoom is kept in [kMinZoom, kMaxZoom].
void pan(Viewport& viewport, const MapTransform& transform, Real length, Real width, int dx,
         int dy);
void zoom_by(Viewport& viewport, Real factor);
void centre_on(Viewport& viewport, Real x, Real y);

}  // namespace rainslide::tui
