// World <-> map-cell transform with pan and zoom.
#include "tui/viewport.hpp"

#include <algorithm>
#include <cmath>

namespace rainslide::tui {

namespace {
constexpr Real kBoundaryTie = MapTransform::kBoundaryTie;
}  // namespace

Real MapTransform::world_x(int c) const { return x0 + (c - area.x + 0.5) * per_col; }
Real MapTransform::world_y(int r) const { return y0 + (r - area.y + 0.5) * per_row; }

Real whole_spacings(Real fit, Real spacing) {
  // A fit a rounding above a whole number of spacings is that number.
  return std::max(1.0, std::ceil(fit / spacing - kBoundaryTie));
}

Real lattice_fraction(Real cell, Real spacing) {
  if (cell >= spacing * (1 - kBoundaryTie)) return cell;
  return spacing / std::ceil(spacing / cell - kBoundaryTie);
}

MapTransform make_transform(const Rect& area, Real length, Real width, const Viewport& viewport,
                            Real spacing) {
  MapTransform t;
  t.area = area;
  const int w = std::max(1, area.w), h = std::max(1, area.h);
  Real fit = std::max(length / w, width / (h * kCellAspect));
  if (!(fit > 0)) fit = 1;  // empty domain (no snapshot yet): any finite scale will do
  if (spacing > 0) fit = spacing * whole_spacings(fit, spacing);
  t.per_col = fit / std::clamp(viewport.zoom, kMinZoom, kMaxZoom);
  t.per_row = t.per_col * kCellAspect;
  if (spacing > 0) {
    t.per_col = lattice_fraction(t.per_col, spacing);
    t.per_row = lattice_fraction(t.per_row, spacing);
  }
  const Real cx = viewport.centre_x.value_or(length / 2);
  const Real cy = viewport.centre_y.value_or(width / 2);
  t.x0 = std::round((cx - t.per_col * w / 2) / t.per_col) * t.per_col;
  t.y0 = std::round((cy - t.per_row * h / 2) / t.per_row) * t.per_row;
  return t;
}

void pan(Viewport& viewport, const MapTransform& transform, Real length, Real width, int dx,
         int dy) {
  constexpr Real kStep = 0.125;  // of the visible extent per key press
  const Real cx = viewport.centre_x.value_or(length / 2);
  const Real cy = viewport.centre_y.value_or(width / 2);
  viewport.centre_x = std::clamp(cx + dx * kStep * transform.per_col * transform.area.w, 0.0, length);
  viewport.centre_y = std::clamp(cy + dy * kStep * transform.per_row * transform.area.h, 0.0, width);
}

void zoom_by(Viewport& viewport, Real factor) {
  viewport.zoom = std::clamp(viewport.zoom * factor, kMinZoom, kMaxZoom);
  if (viewport.zoom == kMinZoom) {  // fully zoomed out: the whole slope, centred again
    viewport.centre_x.reset();
    viewport.centre_y.reset();
  }
}

void centre_on(Viewport& viewport, Real x, Real y) {
  viewport.centre_x = x;
  viewport.centre_y = y;
}

}  // namespace rainslide::tui
