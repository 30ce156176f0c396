// The inspect cursor, its panel and the intervention keys' Lua lines (inspect.hpp).
#include "tui/inspect.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "tui/panels.hpp"
#include "tui/views.hpp"

namespace rainslide::tui {

namespace {

std::string number_17(Real v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string fs_text(Real fs) {
  if (std::isinf(fs)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", fs);
  return buf;
}

std::string region_fields(const engine::Region& r) {
  return "x = " + number_17(r.x) + ", y = " + number_17(r.y) + ", w = " + number_17(r.w) +
         ", h = " + number_17(r.h);
}

Real cell_size(const Snapshot& s) { return s.surface_cell > 0 ? s.surface_cell : 1; }

void clamp_cursor(Inspect& in, const Snapshot& s) {
  const Real c = cell_size(s);
  in.x = std::clamp(in.x, c / 2, std::max(c / 2, s.slope_length - c / 2));
  in.y = std::clamp(in.y, c / 2, std::max(c / 2, s.slope_width - c / 2));
}

void restart_history(Inspect& in) {
  in.fs_history.clear();
  in.history_step = -1;
  in.history_particle = -1;
}

}  // namespace

void toggle_inspect(Inspect& in, const Snapshot& s) {
  in.on = !in.on;
  if (in.on && in.x < 0) {
    const Real c = cell_size(s);
    in.x = (std::floor(s.slope_length / 2 / c) + 0.5) * c;
    in.y = (std::floor(s.slope_width / 2 / c) + 0.5) * c;
    restart_history(in);
  }
}

void move_cursor(Inspect& in, const Snapshot& s, int dx, int dy) {
  const Real c = cell_size(s);
  in.x += dx * c;
  in.y += dy * c;
  clamp_cursor(in, s);
  restart_history(in);
}

void place_cursor(Inspect& in, const Snapshot& s, Real x, Real y) {
  in.x = x;
  in.y = y;
  clamp_cursor(in, s);
  restart_history(in);
}

engine::Region brush_region(const Inspect& in, const Snapshot& s) {
  const Real half = in.brush / 2;
  const Real x0 = std::max<Real>(0, in.x - half), y0 = std::max<Real>(0, in.y - half);
  const Real x1 = std::min(s.slope_length, in.x + half), y1 = std::min(s.slope_width, in.y + half);
  return {x0, y0, x1 - x0, y1 - y0};
}

std::string intervention_line(engine::InterventionKind kind, const Inspect& in, const Snapshot& s) {
  const engine::Region r = brush_region(in, s);
  using K = engine::InterventionKind;
  switch (kind) {
    case K::kCut: return "cut { " + region_fields(r) + " }";
    case K::kLoad: return "add_load { " + region_fields(r) + ", mass = " + number_17(s.mass) + " }";
    case K::kDrain: return "drain { " + region_fields(r) + ", level = 0.2 }";
    case K::kRoots: {
      const Real c = s.cohesion_low > 0 ? s.cohesion_low : 0.01;
      return "roots { " + region_fields(r) + ", cohesion = " + number_17(c) + " }";
    }
    case K::kWall: {
      // At the brush's downslope edge, inside the slope.
      const Real x = std::min(r.x + r.w, std::nextafter(s.slope_length, Real{0}));
      return "wall { x = " + number_17(x) + ", y = " + number_17(r.y) + ", h = " + number_17(r.h) +
             " }";
    }
  }
  return {};
}

std::string asset_line(Inspect& in, const Snapshot& s) {
  const engine::Region r = brush_region(in, s);
  return "asset { name = \"house " + std::to_string(++in.houses) + "\", " + region_fields(r) + " }";
}

std::optional<InspectReply> inspect_action(Inspect& in, Action action, const Snapshot& s) {
  using K = engine::InterventionKind;
  const auto send = [&](K kind) { return InspectReply{intervention_line(kind, in, s), ""}; };
  if (action == Action::kInspect) {
    toggle_inspect(in, s);
    return InspectReply{"", in.on ? "inspect: arrows move the cursor; c m d g w u H act on the brush"
                                  : "inspect off"};
  }
  const bool intervention = action == Action::kCut || action == Action::kLoad ||
                            action == Action::kDrain || action == Action::kRoots ||
                            action == Action::kWall || action == Action::kAsset ||
                            action == Action::kBrushBigger || action == Action::kBrushSmaller;
  if (!in.on) {
    if (intervention) return InspectReply{"", "p first: the cursor marks where"};
    if (action == Action::kUndo) return InspectReply{"undo()", ""};
    return std::nullopt;
  }
  switch (action) {
    case Action::kPanLeft: move_cursor(in, s, -1, 0); return InspectReply{};
    case Action::kPanRight: move_cursor(in, s, 1, 0); return InspectReply{};
    case Action::kPanUp: move_cursor(in, s, 0, -1); return InspectReply{};
    case Action::kPanDown: move_cursor(in, s, 0, 1); return InspectReply{};
    case Action::kCut: return send(K::kCut);
    case Action::kLoad: return send(K::kLoad);
    case Action::kDrain: return send(K::kDrain);
    case Action::kRoots: return send(K::kRoots);
    case Action::kWall: return send(K::kWall);
    case Action::kUndo: return InspectReply{"undo()", ""};
    case Action::kAsset: return InspectReply{asset_line(in, s), ""};
    case Action::kBrushBigger:
    case Action::kBrushSmaller:
      in.brush = std::clamp(action == Action::kBrushBigger ? in.brush * 2 : in.brush / 2, kMinBrush,
                            kMaxBrush);
      return InspectReply{"", "brush " + format_number(in.brush)};
    default: return std::nullopt;
  }
}

int particle_at(const Snapshot& s, Real x, Real y) {
  int best = -1;
  Real best2 = s.grid_spacing * s.grid_spacing;
  for (int i = 0; i < s.size(); ++i) {
    if (!s.on_slope(i)) continue;
    const Real dx = s.x[static_cast<std::size_t>(i)] - x, dy = s.y[static_cast<std::size_t>(i)] - y;
    const Real d2 = dx * dx + dy * dy;
    if (d2 < best2) {
      best2 = d2;
      best = i;
    }
  }
  return best;
}

void note_inspect(const Inspect& in, const Snapshot& s) {
  if (!in.on || in.x < 0 || s.observables.step == in.history_step) return;
  const int i = particle_at(s, in.x, in.y);
  if (i != in.history_particle) {
    in.fs_history.clear();
    in.history_particle = i;
  }
  in.history_step = s.observables.step;
  if (i < 0) return;
  in.fs_history.push_back(s.safety[static_cast<std::size_t>(i)]);
  if (in.fs_history.size() > kFsHistory) in.fs_history.erase(in.fs_history.begin());
}

std::vector<InspectLine> inspect_lines(const Inspect& in, const Snapshot& s) {
  std::vector<InspectLine> lines;
  if (s.surface_nx <= 0 || s.surface_ny <= 0) return lines;
  char at[64];
  std::snprintf(at, sizeof at, "(%.1f, %.1f)  brush %g", in.x, in.y, in.brush);
  lines.push_back({"at", at});
  const Real c = cell_size(s);
  const int cx = std::clamp(static_cast<int>(in.x / c), 0, s.surface_nx - 1);
  const int cy = std::clamp(static_cast<int>(in.y / c), 0, s.surface_ny - 1);
  const auto cell = static_cast<std::size_t>(cx) * static_cast<std::size_t>(s.surface_ny) +
                    static_cast<std::size_t>(cy);
  const Real factor = s.surface_friction_factor[cell];
  lines.push_back({"friction", "mu_s " + format_number(s.static_friction_base * factor) + " (f " +
                                   format_number(factor) + ")"});
  lines.push_back({"cohesion", format_number(s.surface_cohesion[cell])});
  const bool flat = s.toe >= 0 && in.x > s.toe;
  lines.push_back({"slope", flat ? std::string("0 deg (runout)") : format_number(s.slope_angle) + " deg"});
  for (std::size_t a = 0; a < s.assets.size(); ++a)
    if (s.assets[a].region.contains(in.x, in.y))
      lines.push_back({"asset", s.assets[a].name + ", hit " + std::to_string(s.asset_hits[a])});
  const int i = particle_at(s, in.x, in.y);
  if (i < 0) {
    lines.push_back({"particle", "none (bare ground)"});
    return lines;
  }
  const auto k = static_cast<std::size_t>(i);
  if (s.has_water_capacity) {
    lines.push_back({"water", "S " + format_number(s.saturation[k])});
    lines.push_back({"pore pr.", "r_u " + format_number(s.pore_pressure_ratio[k])});
  } else {
    lines.push_back({"water", "w/m " + format_number(s.water_ratio[k])});
  }
  const bool moving = s.status[k] == engine::ParticleStatus::kMoving;
  std::string what(1, '#');  // appended, not "#" + ...: GCC 12 warns wrongly on that (-Wrestrict)
  what += std::to_string(i);
  what += moving ? " moving" : " at rest";
  if (s.held[k] != 0) what += ", on a wall";
  lines.push_back({"particle", what});
  lines.push_back({"driving", format_number(s.driving[k])});
  lines.push_back({"resisting", format_number(s.resisting[k])});
  lines.push_back({"FS", fs_text(s.safety[k]) + "  inf-slope " + fs_text(s.infinite_slope_safety[k])});
  return lines;
}

std::u32string fs_sparkline(const std::vector<Real>& history, int width, const Glyphs& g) {
  std::u32string out;
  if (width <= 0) return out;
  const std::size_t shown = std::min(history.size(), static_cast<std::size_t>(width));
  for (std::size_t k = history.size() - shown; k < history.size(); ++k) {
    const Real fs = history[k];
    const Real level = std::isfinite(fs) ? std::clamp(fs / 2, Real{0}, Real{1}) : 1;
    out.push_back(g.bars[static_cast<std::size_t>(std::lround(level * 7)) + 1]);
  }
  return out;
}

void draw_inspect(CellBuffer& buf, const Rect& box, const Inspect& in, const Snapshot& s,
                  const Glyphs& g) {
  draw_box(buf, box, "inspect", g, "c cut m load d drain g roots w wall u undo");
  const Rect inner{box.x + 1, box.y + 1, box.w - 2, box.h - 2};
  if (inner.w <= 0 || inner.h <= 0) return;
  buf.fill(inner, U' ', {});
  const std::vector<InspectLine> lines = inspect_lines(in, s);
  int y = inner.y;
  constexpr int kLabel = 10;
  for (const InspectLine& line : lines) {
    if (y >= inner.y + inner.h - 1) break;  // the last row is the sparkline
    buf.text(inner.x + 1, y, line.label, {Role::kLabel, kNone}, kLabel, !g.unicode);
    buf.text(inner.x + 1 + kLabel, y, line.value, {Role::kValue, kBold}, inner.w - kLabel - 1,
             !g.unicode);
    ++y;
  }
  const int spark_y = inner.y + inner.h - 1;
  buf.text(inner.x + 1, spark_y, "FS(t)", {Role::kLabel, kNone}, kLabel, !g.unicode);
  const std::u32string spark = fs_sparkline(in.fs_history, inner.w - kLabel - 1, g);
  for (std::size_t k = 0; k < spark.size(); ++k) {
    const Real fs = in.fs_history[in.fs_history.size() - spark.size() + k];
    buf.put(inner.x + 1 + kLabel + static_cast<int>(k), spark_y, spark[k],
            {fs < 1 ? Role::kBad : Role::kChartSafety, kNone});
  }
}

void draw_hillside(CellBuffer& buf, const MapTransform& t, const Snapshot& s, const Inspect* in,
                   const Glyphs& g) {
  const Rect& a = t.area;
  // Assets: their cells hold their initial, where the slope leaves them bare.
  for (std::size_t k = 0; k < s.assets.size(); ++k) {
    const engine::Region& r = s.assets[k].region;
    const char32_t mark = s.assets[k].name.empty()
                              ? U'#'
                              : static_cast<char32_t>(std::toupper(
                                    static_cast<unsigned char>(s.assets[k].name[0])));
    const Style style{s.asset_hits[k] > 0 ? Role::kBad : Role::kWarn, kBold};
    for (int row = t.row(r.y); row <= t.row(std::nextafter(r.y + r.h, r.y)); ++row)
      for (int col = t.col(r.x); col <= t.col(std::nextafter(r.x + r.w, r.x)); ++col) {
        if (!a.contains(col, row)) continue;
        if (buf.at(col, row).glyph == U' ') buf.put(col, row, mark, style);
      }
  }
  for (const engine::Intervene& iv : s.interventions) {
    if (iv.kind != engine::InterventionKind::kWall) continue;
    const int col = t.col(iv.region.x);
    for (int row = t.row(iv.region.y); row <= t.row(std::nextafter(iv.region.y + iv.region.h, iv.region.y)); ++row)
      if (a.contains(col, row)) buf.put(col, row, g.vertical, {Role::kTitle, kBold});
  }
  if (in == nullptr || !in->on) return;
  const engine::Region r = brush_region(*in, s);
  const int c0 = t.col(r.x), c1 = t.col(std::nextafter(r.x + r.w, r.x));
  const int r0 = t.row(r.y), r1 = t.row(std::nextafter(r.y + r.h, r.y));
  for (int row = r0; row <= r1; ++row)
    for (int col = c0; col <= c1; ++col) {
      if (!a.contains(col, row)) continue;
      const bool edge = row == r0 || row == r1 || col == c0 || col == c1;
      if (!edge) continue;
      const Cell& cell = buf.at(col, row);
      buf.put(col, row, cell.glyph == U' ' ? U'+' : cell.glyph, {Role::kFollow, kReverse});
    }
  const int col = t.col(in->x), row = t.row(in->y);
  if (a.contains(col, row)) buf.put(col, row, U'+', {Role::kFollow, kBold | kReverse});
}

}  // namespace rainslide::tui
