// World <-> map-cell transform with pan and zoom.
#include "tui/viewport.hpp"

#include <algorithm>
#include <cmath>

namespace rainslide::tui {

int MapTransform::col(Real x) const {
  return area.x + static_cast<int>(std::floor((x - x0) / per_col));
}
int MapTransform::row(Real y) const {
  return area.y + static_cast<int>(std::floor((y - y0) / per_row));
}
Real MapTransform::world_x(int c) const { return x0 + (c - area.x + 0.5) * per_col; }
Real MapTransform::world_y(int r) const { return y0 + (r - area.y + 0.5) * per_row; }

MapTransform make_transform(const Rect& area, Real length, Real width, const Viewport& viewport) {
  MapTransform t;
  t.area = area;
  const int w = std::max(1, area.w), h = std::max(1, area.h);
  Real fit = std::max(length / w, width / (h * kCellAspect));
  if (!(fit > 0)) fit = 1;  // empty domain (no snapshot yet): any finite scale will do
  t.per_col = fit / std::clamp(viewport.zoom, kMinZoom, kMaxZoom);
  t.per_row = t.per_col * kCellAspect;
  const Real cx = viewport.centre_x.value_or(length / 2);
  const Real cy = viewport.centre_y.value_or(width / 2);
  t.x0 = cx - t.per_col * w / 2;
  t.y0 = cy - t.per_row * h / 2;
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
