// The slope map: aggregate particles per cell, then one glyph per cell for the current view.
#include "tui/map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rainslide::tui {

std::vector<MapCell> aggregate(const Snapshot& s, const MapTransform& t) {
  const Rect& a = t.area;
  std::vector<MapCell> cells(static_cast<std::size_t>(std::max(0, a.w)) *
                             static_cast<std::size_t>(std::max(0, a.h)));
  for (auto& c : cells)
    c.min_safety = c.min_infinite_safety = std::numeric_limits<Real>::infinity();
  // Overlap of [lo, hi) with the cells along one axis, in cell units: cell k covers [k, k + 1).
  auto spread = [](Real lo, Real hi, int n, auto&& take) {
    const int k0 = std::max(0, static_cast<int>(std::floor(lo)));
    const int k1 = std::min(n - 1, static_cast<int>(std::floor(hi)));
    for (int k = k0; k <= k1; ++k) {
      const Real overlap = std::min(hi, k + 1.0) - std::max(lo, static_cast<Real>(k));
      if (overlap > 0) take(k, overlap);
    }
  };
  const Real half = s.grid_spacing / 2;
  for (int i = 0; i < s.size(); ++i) {
    if (!s.on_slope(i)) continue;
    // The particle's site in cell units; its share of a cell's area is the product of the
    // overlaps along x and y.
    const Real u0 = (s.x[i] - half - t.x0) / t.per_col, u1 = (s.x[i] + half - t.x0) / t.per_col;
    const Real v0 = (s.y[i] - half - t.y0) / t.per_row, v1 = (s.y[i] + half - t.y0) / t.per_row;
    spread(v0, v1, a.h, [&](int row, Real oy) {
      spread(u0, u1, a.w, [&](int col, Real ox) {
        cells[static_cast<std::size_t>(row) * a.w + col].density += ox * oy;
      });
    });
    const int col = t.col(s.x[i]) - a.x, row = t.row(s.y[i]) - a.y;
    if (col < 0 || row < 0 || col >= a.w || row >= a.h) continue;
    MapCell& c = cells[static_cast<std::size_t>(row) * a.w + col];
    ++c.count;
    c.sum_water += s.water_ratio[i];
    c.sum_saturation += s.saturation[i];
    c.sum_pore_pressure += s.pore_pressure_ratio[i];
    if (s.status[i] == engine::ParticleStatus::kMoving) {
      ++c.moving;
      c.max_speed = std::max(c.max_speed, s.speed(i));
      c.sum_vx += s.vx[i];
      c.sum_vy += s.vy[i];
    } else {
      c.min_safety = std::min(c.min_safety, s.safety[i]);
      c.min_infinite_safety = std::min(c.min_infinite_safety, s.infinite_slope_safety[i]);
    }
  }
  return cells;
}

namespace {

// Mean of a surface field over the surface cells a map cell covers.
Real field_mean(const Snapshot& s, const std::vector<Real>& field, Real xa, Real xb, Real ya,
                Real yb) {
  if (s.surface_nx == 0 || s.surface_ny == 0) return 0;
  auto clampi = [](int v, int n) { return std::clamp(v, 0, n - 1); };
  const int i0 = clampi(static_cast<int>(std::floor(xa / s.surface_cell)), s.surface_nx);
  const int i1 = clampi(static_cast<int>(std::ceil(xb / s.surface_cell)) - 1, s.surface_nx);
  const int j0 = clampi(static_cast<int>(std::floor(ya / s.surface_cell)), s.surface_ny);
  const int j1 = clampi(static_cast<int>(std::ceil(yb / s.surface_cell)) - 1, s.surface_ny);
  Real sum = 0;
  int n = 0;
  for (int i = i0; i <= std::max(i0, i1); ++i)
    for (int j = j0; j <= std::max(j0, j1); ++j) {
      sum += field[static_cast<std::size_t>(i) * s.surface_ny + j];
      ++n;
    }
  return sum / n;
}

}  // namespace

void draw_map(CellBuffer& buf, const MapTransform& t, const Snapshot& s, View view,
              const ViewScale& scale, const MapOverlay& overlay, const Glyphs& g) {
  const Rect& a = t.area;
  buf.fill(a, U' ', {});
  const std::vector<MapCell> cells = aggregate(s, t);
  for (int row = 0; row < a.h; ++row) {
    for (int col = 0; col < a.w; ++col) {
      const int sx = a.x + col, sy = a.y + row;
      const Real wx = t.world_x(sx), wy = t.world_y(sy);
      const bool inside = wx >= 0 && wx < s.slope_length && wy >= 0 && wy < s.slope_width;
      if (!inside) continue;  // beyond the domain: blank
      const MapCell& c = cells[static_cast<std::size_t>(row) * a.w + col];
      const bool moving = c.moving > 0;
      char32_t glyph = U' ';
      Style style;
      switch (view) {
        case View::kState:
          if (moving) {
            glyph = moving_glyph(g, c.sum_vx, c.sum_vy, c.max_speed);
            style = {c.max_speed >= kFastSpeed ? Role::kMovingFast : Role::kMovingSlow, kBold};
          } else if (c.count > 0) {
            const bool sparse = c.density < kSparseDensity;
            glyph = sparse ? g.resting_sparse : g.resting;
            style = {Role::kResting, kNone};
          }
          break;
        case View::kWater:
          if (c.count > 0) {
            // Fixed bins: S with a capacity, decades of w/m without one (paper reading).
            const int bin = s.has_water_capacity ? saturation_bin(c.sum_saturation / c.count)
                                                 : water_decade_bin(c.sum_water / c.count);
            glyph = level_glyph(g, bin);
            style = level_style(bin);
          }
          break;
        case View::kPorePressure:
          if (c.count > 0) {
            const int bin = pore_pressure_bin(c.sum_pore_pressure / c.count);
            glyph = level_glyph(g, bin);
            style = level_style(bin);
          }
          break;
        case View::kSafety:
        case View::kInfiniteSlopeSafety:
          if (moving) {  // a mover has no factor of safety that "holds"
            glyph = moving_glyph(g, c.sum_vx, c.sum_vy, 0);
            style = {Role::kMovingSlow, kBold};
          } else if (c.count > 0) {
            const int bin =
                safety_bin(view == View::kSafety ? c.min_safety : c.min_infinite_safety);
            glyph = safety_glyph(g, bin);
            style = safety_style(bin);
          }
          break;
        case View::kFriction:
        case View::kCohesion: {
          const Real xa = t.x0 + col * t.per_col, ya = t.y0 + row * t.per_row;
          const bool friction = view == View::kFriction;
          Real v = field_mean(s, friction ? s.surface_friction_factor : s.surface_cohesion, xa,
                              xa + t.per_col, ya, ya + t.per_row);
          const int bin = ramp_bin(v, scale);
          glyph = g.ramp[bin];
          style = {ramp_role(bin), c.count > 0 ? kBold : kDim};
          break;
        }
        case View::kDensity:
          if (c.density >= kDensityShown) {
            const int bin = density_bin(c.density);
            glyph = g.ramp[bin];
            style = {ramp_role(bin), kNone};
          }
          break;
      }
      if (glyph == U' ' && s.toe >= 0 && t.col(s.toe) == sx) {
        glyph = g.toe;
        style = {Role::kToe, kDim};
      }
      buf.put(sx, sy, glyph, style);
    }
  }
  if (overlay.track) {
    for (const auto& [x, y] : *overlay.track) {
      const int sx = t.col(x), sy = t.row(y);
      if (a.contains(sx, sy)) buf.put(sx, sy, g.track, {Role::kTrack, kBold});
    }
  }
  if (overlay.follow >= 0 && overlay.follow < s.size() && s.on_slope(overlay.follow)) {
    const int sx = t.col(s.x[overlay.follow]), sy = t.row(s.y[overlay.follow]);
    if (a.contains(sx, sy)) buf.put(sx, sy, g.follow, {Role::kFollow, kBold | kReverse});
  }
  draw_hillside(buf, t, s, overlay.inspect, g);  // walls, assets, the brush
}

std::optional<int> pick_particle(const Snapshot& s, const MapTransform& t, int col, int row) {
  if (!t.area.contains(col, row)) return std::nullopt;
  const Real wx = t.world_x(col), wy = t.world_y(row);
  // Distances measured in cells, so a click picks what looks nearest on screen.
  Real best = 1.5 * 1.5;
  std::optional<int> pick;
  for (int i = 0; i < s.size(); ++i) {
    if (!s.on_slope(i)) continue;
    const Real dx = (s.x[i] - wx) / t.per_col, dy = (s.y[i] - wy) / t.per_row;
    const Real d2 = dx * dx + dy * dy;
    if (d2 < best) {
      best = d2;
      pick = i;
    }
  }
  return pick;
}

}  // namespace rainslide::tui
