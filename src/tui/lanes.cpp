// The two-lane screen: two maps, their status lines, an overlaid strip chart, one log.
#include "tui/lanes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "engine/units.hpp"
#include "tui/map.hpp"
#include "tui/panels.hpp"
#include "tui/screen.hpp"
#include "tui/views.hpp"

namespace rainslide::tui {

namespace {
constexpr Style kLabelStyle{Role::kLabel, kNone};
constexpr Style kLaneA{Role::kChartKe, kNone};   // A's bars (KE's colour, as on one lane)
constexpr Style kLaneB{Role::kScript, kBold};    // B's markers: another colour and a glyph
constexpr int kLabel = 4;                        // chart row labels

char32_t lane_b_mark(const Glyphs& g) { return g.unicode ? U'\u2022' : U'o'; }

// The same columns of both lanes: a lane that has fewer samples (it ended first) leaves the
// rest of its columns empty, so equal times share a column.
struct Columns {
  std::vector<Sample> a, b;
};
Columns columns(const History& a, const History& b, int width) {
  std::vector<Sample> sa = a.with_pending(), sb = b.with_pending();
  const std::size_t n = std::max(sa.size(), sb.size());
  const auto pad = [n](std::vector<Sample>& v) {
    Sample none;
    none.time = v.empty() ? 0 : v.back().time;
    v.resize(n, none);
  };
  pad(sa);
  pad(sb);
  return {resample(sa, width), resample(sb, width)};
}

// Lane A as bars from the bottom of `rows` rows, lane B as one marker in the row its value
// reaches; both on 0 .. max.
void overlay(CellBuffer& buf, int x, int top, int rows, const std::vector<double>& a,
             const std::vector<double>& b, double max, Style style_a, const Glyphs& g) {
  if (rows <= 0 || max <= 0) return;
  for (std::size_t c = 0; c < a.size(); ++c) {
    if (!(a[c] > 0)) continue;  // nothing, or no FS seen yet
    const int eighths = static_cast<int>(std::lround(std::min(a[c] / max, 1.0) * rows * 8));
    for (int r = 0; r < rows; ++r) {
      const int level = std::clamp(eighths - 8 * r, 0, 8);
      if (level > 0)
        buf.put(x + static_cast<int>(c), top + rows - 1 - r, g.bars[static_cast<std::size_t>(level)], style_a);
    }
  }
  for (std::size_t c = 0; c < b.size(); ++c) {
    if (!(b[c] > 0)) continue;
    const int r = std::clamp(static_cast<int>(std::ceil(std::min(b[c] / max, 1.0) * rows)) - 1, 0, rows - 1);
    buf.put(x + static_cast<int>(c), top + rows - 1 - r, lane_b_mark(g), kLaneB);
  }
}

template <class F>
std::vector<double> series(const std::vector<Sample>& cols, F value) {
  std::vector<double> v;
  double last = std::numeric_limits<double>::quiet_NaN();  // a column no frame saw shows the
                                                          // one before (FS is noted per frame)
  for (const auto& c : cols) {
    const double x = value(c);
    if (!std::isnan(x)) last = x;
    v.push_back(last);
  }
  return v;
}

double max_of(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (const double x : a) m = std::max(m, x);
  for (const double x : b) m = std::max(m, x);
  return m;
}

}  // namespace

LaneLayout compute_lane_layout(int width, int height) {
  LaneLayout l;
  l.base = compute_layout(width, height);
  if (l.base.too_small) return l;
  Layout& b = l.base;
  int middle = height - 2 - (b.footer.y - b.chart.y);
  // The two maps are the same size, so they show the slope at the same scale; a spare row
  // goes to the chart, a spare column stays blank.
  l.side_by_side = width >= kLanesSideBySideWidth;
  if (l.side_by_side) {
    b.map = {0, 1, width / 2, middle};
    l.map_b = {width / 2, 1, width / 2, middle};
  } else {
    middle -= middle % 2;
    b.map = {0, 1, width, middle / 2};
    l.map_b = {0, 1 + middle / 2, width, middle / 2};
  }
  b.status = b.legend = Rect{};
  const int chart_w = width * 11 / 20, bottom = height - 2 - middle;
  b.chart = {0, 1 + middle, chart_w, bottom};
  b.log = {chart_w, 1 + middle, width - chart_w, bottom};
  return l;
}

std::string lane_status(const Snapshot& s, int width) {
  const auto& o = s.observables;
  const std::string fs = std::isnan(s.slope.min_factor_of_safety)
                             ? std::string("none")
                             : format_number(s.slope.min_factor_of_safety);
  const std::string t = format_clock(o.rain_time, s.dt);
  const std::string rain = format_number(s.rain_intensity) + (s.rain_intensity > 0 ? "" : " (dry)");
  const std::string events = std::to_string(s.event_count), moving = std::to_string(o.moving),
                    left = std::to_string(o.left);
  for (const std::string& line :
       {s.run.state + "  t " + t + "  I " + rain + "  events " + events + "  moving " + moving +
            "  left " + left + "  min FS " + fs,
        "t " + t + "  I " + rain + "  ev " + events + "  mov " + moving + "  left " + left + "  FS " + fs,
        "t " + t + " I " + format_number(s.rain_intensity) + " ev " + events + " mov " + moving})
    if (static_cast<int>(line.size()) <= width) return line;
  return "t " + t;
}

void draw_lane_chart(CellBuffer& buf, const Rect& box, const History& ha, const History& hb,
                     const Snapshot& s, const Glyphs& g) {
  const Rect in = box.inner();
  const Columns cols = columns(ha, hb, std::max(0, in.w - kLabel));
  const auto ke = [](const Sample& c) { return c.kinetic_energy; };
  const auto mov = [](const Sample& c) { return static_cast<double>(c.moving); };
  const auto ke_a = series(cols.a, ke), ke_b = series(cols.b, ke);
  const auto mov_a = series(cols.a, mov), mov_b = series(cols.b, mov);
  const double ke_max = max_of(ke_a, ke_b);
  const std::string mov_max = std::to_string(static_cast<long>(max_of(mov_a, mov_b)));
  const std::string bar(encode_utf8(std::u32string(1, g.bars[8])));
  const std::string mark(encode_utf8(std::u32string(1, lane_b_mark(g))));
  std::string title;
  for (const std::string& t : {"lanes: " + bar + " A  " + mark + " B   KE max " + format_number(ke_max) +
                                   ", moving max " + mov_max,
                               bar + " A " + mark + " B  KE " + format_number(ke_max) + ", mov " + mov_max,
                               bar + " A " + mark + " B"}) {
    title = t;
    if (static_cast<int>(decode_utf8(title).size()) + 2 <= box.w - 4) break;
  }
  std::string footer;
  const auto samples = ha.with_pending();
  if (!samples.empty())
    footer = "dyn. time 0 .. " + format_number(samples.back().time) +
             (s.units == engine::Units::kCgs ? " s" : "");
  draw_box(buf, box, title, g, footer);
  if (in.h < 4) return;
  // Rows: the least FS (2) at the bottom, the rain of each lane (1 each) when there is room,
  // then the movers and the kinetic energy sharing the rest.
  constexpr int kSafetyRows = 2;
  int spare = in.h - kSafetyRows;
  const bool rain_rows = spare >= 5;
  if (rain_rows) spare -= 2;
  const int mov_rows = std::max(1, spare / 3);
  const int ke_rows = std::max(1, spare - mov_rows);
  int y = in.y;
  buf.text(in.x, y, "KE", kLabelStyle, kLabel, !g.unicode);
  overlay(buf, in.x + kLabel, y, ke_rows, ke_a, ke_b, ke_max, kLaneA, g);
  y += ke_rows;
  buf.text(in.x, y, "mov", kLabelStyle, kLabel, !g.unicode);
  overlay(buf, in.x + kLabel, y, mov_rows, mov_a, mov_b, max_of(mov_a, mov_b), {Role::kChartMoving, kNone}, g);
  y += mov_rows;
  if (rain_rows) {
    const auto rain = [](const Sample& c) { return c.rain_intensity; };
    const auto ra = series(cols.a, rain), rb = series(cols.b, rain);
    const double rain_max = max_of(ra, rb);
    buf.text(in.x, y, "rn A", kLabelStyle, kLabel, !g.unicode);
    overlay(buf, in.x + kLabel, y++, 1, ra, {}, rain_max, {Role::kInfo, kNone}, g);
    buf.text(in.x, y, "rn B", kLabelStyle, kLabel, !g.unicode);
    // B's own row, drawn as markers where it rains (a one-row bar could not hold both).
    for (std::size_t c = 0; c < rb.size(); ++c)
      if (rb[c] > 0) {
        const int eighths = std::clamp(static_cast<int>(std::lround(rb[c] / rain_max * 8)), 1, 8);
        buf.put(in.x + kLabel + static_cast<int>(c), y, g.bars[static_cast<std::size_t>(eighths)], kLaneB);
      }
    ++y;
  }
  // The least FS on the one-lane chart's fixed scale, 1 between the two rows.
  const int fs_top = in.y + in.h - kSafetyRows;
  buf.text(in.x, fs_top, "FS>1", kLabelStyle, kLabel, !g.unicode);
  buf.text(in.x, fs_top + 1, " <1", kLabelStyle, kLabel, !g.unicode);
  const auto fs = [](const Sample& c) { return c.min_safety; };
  const auto shift = [&](std::vector<double> v) {  // to 0 .. (high - low) above the scale's low end
    for (double& x : v) x = std::clamp(x - kChartSafetyLow, 1e-9, kChartSafetyHigh - kChartSafetyLow);
    return v;
  };
  overlay(buf, in.x + kLabel, fs_top, kSafetyRows, shift(series(cols.a, fs)), shift(series(cols.b, fs)),
          kChartSafetyHigh - kChartSafetyLow, {Role::kChartSafety, kNone}, g);
}

LaneLayout draw_lane_screen(CellBuffer& buf, const LaneView& a, const LaneView& b, const UiState& ui,
                            const Glyphs& g) {
  for (const LaneView* lane : {&a, &b}) {
    lane->history->note_min_safety(lane->snapshot->slope.min_factor_of_safety);
    lane->history->note_friction(status_friction(*lane->snapshot, lane->snapshot->static_friction_base));
  }
  const LaneLayout layout = compute_lane_layout(buf.width(), buf.height());
  if (layout.base.too_small) {
    draw_too_small(buf, g);
    return layout;
  }
  buf.clear();
  const Snapshot& s = *a.snapshot;
  draw_header(buf, layout.base.header, s, ui, g);
  for (const auto& [lane, box] : {std::pair{&a, layout.base.map}, std::pair{&b, layout.map_b}}) {
    Layout one = layout.base;
    one.map = box;
    const Snapshot& ls = *lane->snapshot;
    const MapTransform t = map_transform(ui, ls, one);
    const ViewScale scale = view_scale(ui.view, ls);
    std::string title = std::string(1, lane->tag) + ": " + lane->label;
    const std::string view = map_title(ui, ls, box.w - static_cast<int>(title.size()) - 2, g);
    if (static_cast<int>(decode_utf8(title + "  " + view).size()) + 2 <= box.w - 4) title += "  " + view;
    draw_box(buf, box, title, g, std::string(1, lane->tag) + " " + lane_status(ls, box.w - 8));
    const MapOverlay overlay{ui.follow, ui.follow >= 0 && lane == &a ? &ui.track : nullptr};
    draw_map(buf, t, ls, ui.view, scale, overlay, g);
  }
  draw_lane_chart(buf, layout.base.chart, *a.history, *b.history, s, g);
  draw_log(buf, layout.base.log, s.run.log, g, s.run.log_older, s.run.log_newer);
  draw_footer(buf, layout.base.footer, ui, g);
  if (ui.log_expanded) draw_log_overlay(buf, layout.base, s.run, g);
  if (ui.help) draw_help(buf, g, ui.help_scroll);
  return layout;
}

}  // namespace rainslide::tui
