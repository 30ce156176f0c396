// Drawing the panes around the map from the snapshot and the UI state.
#include "tui/panels.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/units.hpp"

namespace rainslide::tui {

namespace {
constexpr Style kFrameStyle{Role::kFrame, kNone};
constexpr Style kTitleStyle{Role::kTitle, kBold};
constexpr Style kLabelStyle{Role::kLabel, kNone};
constexpr Style kValueStyle{Role::kValue, kBold};

std::string fmt(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

// " s", " cm" ... after a number read in cgs; nothing in the paper's unnamed units.
std::string unit_suffix(engine::Units units, std::string_view dimension) {
  std::string out;
  if (units != engine::Units::kCgs) return out;
  out.push_back(' ');  // appended, not " " + label: GCC 12 warns wrongly on that (-Wrestrict)
  out += engine::unit_label(units, dimension);
  return out;
}

Role run_state_role(const std::string& state) {
  return state == "running"     ? Role::kGood
         : state == "paused"    ? Role::kWarn
         : state == "completed" ? Role::kInfo
                                : Role::kBad;
}
}  // namespace

std::string format_clock(double time, double dt) {
  const int decimals = dt > 0 ? std::clamp(static_cast<int>(std::ceil(-std::log10(dt) - 1e-9)), 2, 6) : 2;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, time);
  return buf;
}

void draw_box(CellBuffer& buf, const Rect& r, std::string_view title, const Glyphs& g,
              std::string_view footer) {
  if (r.w < 2 || r.h < 2) return;
  const int right = r.x + r.w - 1, bottom = r.y + r.h - 1;
  for (int x = r.x + 1; x < right; ++x) {
    buf.put(x, r.y, g.horizontal, kFrameStyle);
    buf.put(x, bottom, g.horizontal, kFrameStyle);
  }
  for (int y = r.y + 1; y < bottom; ++y) {
    buf.put(r.x, y, g.vertical, kFrameStyle);
    buf.put(right, y, g.vertical, kFrameStyle);
  }
  buf.put(r.x, r.y, g.top_left, kFrameStyle);
  buf.put(right, r.y, g.top_right, kFrameStyle);
  buf.put(r.x, bottom, g.bottom_left, kFrameStyle);
  buf.put(right, bottom, g.bottom_right, kFrameStyle);
  auto padded = [](std::string_view text) {
    std::string out(1, ' ');
    out.append(text);
    out.push_back(' ');
    return out;
  };
  if (!title.empty()) buf.text(r.x + 2, r.y, padded(title), kTitleStyle, r.w - 4, !g.unicode);
  if (!footer.empty()) buf.text(r.x + 2, bottom, padded(footer), kLabelStyle, r.w - 4, !g.unicode);
}

void draw_header(CellBuffer& buf, const Rect& r, const Snapshot& s, const UiState& ui, const Glyphs& g) {
  buf.fill(r, U' ', {Role::kTitle, kReverse});
  std::string left = " rainslide  " + s.run.scenario + "  seed " + std::to_string(s.run.seed);
  int x = r.x + buf.text(r.x, r.y, left, {Role::kTitle, kReverse | kBold}, r.w, !g.unicode);
  std::string state = "  " + s.run.state;
  for (auto& c : state) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  x += buf.text(x, r.y, state, {run_state_role(s.run.state), kReverse | kBold}, r.x + r.w - x,
                !g.unicode);
  x += buf.text(x, r.y, "  speed " + format_speed(ui.speed()), {Role::kTitle, kReverse},
                r.x + r.w - x, !g.unicode);
  // How far the run lags the requested speed (while it runs; it cannot lag "max").
  if (!is_max_speed(s.run.speed) && !s.run.paused)
    x += buf.text(x, r.y, "  behind " + fmt("%.1f", s.run.behind) + " s",
                  {s.run.behind > 1 ? Role::kWarn : Role::kTitle, kReverse}, r.x + r.w - x,
                  !g.unicode);
  std::string hint = "?:help  q:quit ";
  if (s.run.frames_per_second > 0) hint = fmt("%.0f fps  ", s.run.frames_per_second) + hint;
  if (r.x + r.w - x > static_cast<int>(hint.size()) + 2)
    buf.text(r.x + r.w - static_cast<int>(hint.size()), r.y, hint, {Role::kTitle, kReverse}, -1, !g.unicode);
}

Real slope_friction_factor(const Snapshot& s) {
  Real sum = 0;
  int n = 0;
  for (int i = 0; i < s.surface_nx; ++i) {
    if (s.toe >= 0 && (i + 0.5) * s.surface_cell >= s.toe) break;  // flat runout beyond
    for (int j = 0; j < s.surface_ny; ++j) {
      sum += s.surface_friction_factor[static_cast<std::size_t>(i) * s.surface_ny + j];
      ++n;
    }
  }
  return n > 0 ? sum / n : 1;
}

Real status_friction(const Snapshot& s, Real coefficient) {
  const Real fraction = s.effective_stress ? 1 - s.slope.mean_pore_pressure_ratio : 1;
  return coefficient * slope_friction_factor(s) * fraction;
}

std::vector<StatusLine> status_lines(const Snapshot& s) {
  const auto& o = s.observables;
  const auto& slope = s.slope;
  const std::string secs = unit_suffix(s.units, "time");
  std::vector<StatusLine> lines;
  auto add = [&](std::string label, std::string value, Style style, int rank,
                 std::string brief = "") {
    lines.push_back({std::move(label), std::move(value), style, std::move(brief), rank});
  };
  // The state and the speed are in the header.
  const std::string rain = format_clock(o.rain_time, s.dt) + secs;
  add("rain clock", s.run.until >= 0 ? rain + " of " + format_number(s.run.until) + secs : rain,
      kValueStyle, 0, rain);
  add("dyn. clock", format_clock(o.dynamics_time, s.dt) + secs, kValueStyle, 8);
  add("step", std::to_string(o.step) + "  (dt " + format_number(s.dt) + secs + ")", kValueStyle, 9,
      std::to_string(o.step));
  const std::string angle = fmt("%g", s.slope_angle) + " deg";
  add("slope",
      s.toe >= 0 ? angle + ", toe x " + fmt("%g", s.toe) + unit_suffix(s.units, "length") : angle,
      kValueStyle, 4, angle);
  add("rain I", fmt("%g", s.rain_intensity) + (s.rain_intensity > 0 ? "  (raining)" : "  (dry)"),
      {s.rain_intensity > 0 ? Role::kInfo : Role::kWarn, kBold}, 1);
  const std::string water = format_number(o.total_water) + unit_suffix(s.units, "mass");
  if (s.has_water_capacity) {
    const bool saturated = slope.mean_saturation >= kSaturated;
    const std::string saturation = fmt("%.2f", slope.mean_saturation);
    add("water", water + ", mean S " + saturation + (saturated ? " (saturated)" : ""),
        {saturated ? Role::kWater5 : Role::kValue, kBold}, 3, water + ", S " + saturation);
    add("r_u",
        fmt("%.2f mean", slope.mean_pore_pressure_ratio) +
            fmt(", %.2f max", slope.max_pore_pressure_ratio),
        kValueStyle, 6,
        fmt("%.2f", slope.mean_pore_pressure_ratio) +
            fmt(", max %.2f", slope.max_pore_pressure_ratio));
  } else {  // unbounded water: no saturation, no pore pressure
    add("water", water + " total (no capacity)", kValueStyle, 3, water);
    add("r_u", "0  (no capacity)", kValueStyle, 6, "0");
  }
  if (std::isnan(slope.min_factor_of_safety)) {
    add("inf-slope FS", "none on a slope", kValueStyle, 2, "none");
  } else {
    const std::string least = format_number(slope.min_factor_of_safety);
    const Role role = slope.below_one > 0                ? Role::kBad
                      : slope.min_factor_of_safety < 1.1 ? Role::kWarn
                                                         : Role::kGood;
    add("inf-slope FS", least + " min (" + std::to_string(slope.below_one) + " < 1)", {role, kBold},
        2, least + " (" + std::to_string(slope.below_one) + " < 1)");
  }
  const Real mu_s = status_friction(s, s.static_friction_base);
  const Real mu_d = status_friction(s, s.dynamic_friction_base);
  add("eff. mu_s", fmt("%.4f", mu_s) + " slope field", kValueStyle, 7, fmt("%.4f", mu_s));
  add("eff. mu_d", fmt("%.4f", mu_d) + " slope field", kValueStyle, 12, fmt("%.4f", mu_d));
  const std::string ke = format_number(o.kinetic_energy);
  add("kinetic E", ke + (s.units == engine::Units::kCgs ? " erg" : " model units"), kValueStyle, 10,
      ke);
  add("moving", std::to_string(o.moving) + "  triggered " + std::to_string(o.triggered),
      {o.moving > 0 ? Role::kMovingSlow : Role::kValue, kBold}, 5,
      std::to_string(o.moving) + "  trig. " + std::to_string(o.triggered));
  // Assets at risk: how many of them an avalanche reached, and how many times.
  std::string hit;
  if (!s.assets.empty()) {
    int reached = 0, hits = 0;
    for (const int h : s.asset_hits) {
      reached += h > 0;
      hits += h;
    }
    hit = "  hit " + std::to_string(reached) + "/" + std::to_string(s.assets.size()) +
          (hits > reached ? " (" + std::to_string(hits) + "x)" : "");
  }
  add("left", std::to_string(o.left) + "  events " + std::to_string(s.event_count) + hit,
      {hit.find("hit 0/") == std::string::npos && !hit.empty() ? Role::kBad : Role::kValue, kBold},
      11);
  if (!s.interventions.empty() || o.removed > 0)
    add("interv.", std::to_string(s.interventions.size()) + " in force, cut " +
                       std::to_string(o.removed) + ", wall " + format_number(s.wall_force),
        kValueStyle, 13, std::to_string(s.interventions.size()));
  return lines;
}

void draw_status(CellBuffer& buf, const Rect& box, const Snapshot& s, const Glyphs& g) {
  draw_box(buf, box, "status", g, kStatusNote);
  const Rect in = box.inner();
  if (in.empty()) return;
  const auto lines = status_lines(s);
  const int room = in.w - kStatusLabelWidth;
  int y = in.y;
  for (const auto& l : lines) {
    if (l.rank >= in.h) continue;  // ranks are 0 .. n-1: the in.h most important fit
    const std::string& value =
        static_cast<int>(decode_utf8(l.value).size()) <= room || l.short_value.empty()
            ? l.value
            : l.short_value;
    buf.text(in.x, y, l.label, kLabelStyle, kStatusLabelWidth - 1, !g.unicode);
    buf.text(in.x + kStatusLabelWidth, y, value, l.style, room, !g.unicode);
    ++y;
  }
}

void draw_legend(CellBuffer& buf, const Rect& box, const std::vector<LegendEntry>& entries,
                 std::string_view view_title, std::string_view note, const Glyphs& g) {
  draw_box(buf, box, "legend: " + std::string(view_title), g, note);
  const Rect in = box.inner();
  if (in.empty()) return;
  const auto n = static_cast<int>(entries.size());
  if (n <= in.h) {  // one entry a row, in full
    for (int k = 0; k < n; ++k) {
      const auto& e = entries[static_cast<std::size_t>(k)];
      if (e.glyph == U' ') {
        buf.text(in.x, in.y + k, e.text, kLabelStyle, in.w, !g.unicode);
        continue;
      }
      buf.put(in.x + 1, in.y + k, e.glyph, e.style);
      buf.text(in.x + 3, in.y + k, e.text, {Role::kDefault, kNone}, in.w - 3, !g.unicode);
    }
    return;
  }
  // Short of rows: the headings go and the glyphs run down two columns (three or more when
  // even two do not hold them all) in their brief form, so no class of the scale is lost. A
  // range "a .. b" too wide for its column shows as "a..": its lower bound, as on a colour bar.
  std::vector<const LegendEntry*> symbols;
  for (const auto& e : entries)
    if (e.glyph != U' ') symbols.push_back(&e);
  const int count = static_cast<int>(symbols.size());
  const int columns = std::max(2, (count + in.h - 1) / in.h);
  const int per_column = std::max(1, (count + columns - 1) / columns);
  const int column_w = in.w / columns;
  for (int k = 0; k < count; ++k) {
    const int col = k / per_column, row = k % per_column;
    if (row >= in.h) continue;
    const LegendEntry& e = *symbols[static_cast<std::size_t>(k)];
    const int x = in.x + col * column_w;
    std::string text(e.brief.empty() ? e.text : e.brief);
    const auto range = text.find(" .. ");
    if (static_cast<int>(decode_utf8(text).size()) > column_w - 2 && range != std::string::npos)
      text = text.substr(0, range) + "..";
    buf.put(x, in.y + row, e.glyph, e.style);
    buf.text(x + 2, in.y + row, text, {Role::kDefault, kNone}, column_w - 2, !g.unicode);
  }
}

namespace {

// Bars from the bottom of `rows` rows: value/max of the full height, eighths via the bar glyphs.
void bars(CellBuffer& buf, int x, int top, int rows, const std::vector<double>& values, double max,
          Style style, const Glyphs& g) {
  if (rows <= 0) return;
  for (std::size_t c = 0; c < values.size(); ++c) {
    const int eighths = max > 0 ? static_cast<int>(std::lround(values[c] / max * rows * 8)) : 0;
    for (int r = 0; r < rows; ++r) {
      const int level = std::clamp(eighths - 8 * r, 0, 8);  // r counts from the bottom
      if (level == 0) continue;
      buf.put(x + static_cast<int>(c), top + rows - 1 - r, g.bars[static_cast<std::size_t>(level)], style);
    }
  }
}

}  // namespace

ChartRows chart_rows(int inner_height) {
  ChartRows r;
  int spare = inner_height - 4;  // the two FS rows, the movers and one KE row come first
  if (spare < 0) return {0, false, false, false};
  r.rain = spare-- > 0;
  r.water = spare-- > 0;
  r.friction = spare-- > 0;
  r.kinetic_energy = 1 + std::max(0, spare);
  return r;
}

void draw_chart(CellBuffer& buf, const Rect& box, const History& history, const Snapshot& s,
                const Glyphs& g) {
  const Rect in = box.inner();
  constexpr int kLabel = 4;
  const std::vector<Sample> samples = history.with_pending();
  const auto cols = resample(samples, std::max(0, in.w - kLabel));
  double ke_max = 0;
  int mov_max = 0;
  std::vector<double> ke, mov;
  for (const auto& c : cols) {
    ke.push_back(c.kinetic_energy);
    mov.push_back(c.moving);
    ke_max = std::max(ke_max, c.kinetic_energy);
    mov_max = std::max(mov_max, c.moving);
  }
  // The longest title that fits the border: a clipped "moving max 2" would misread 26.
  const std::string ke_text = format_number(ke_max),
                    energy = s.units == engine::Units::kCgs ? " erg" : "";
  const std::string moving = std::to_string(mov_max);
  std::string title;
  for (const std::string& t : {"KE max " + ke_text + energy + ", moving max " + moving,
                               "max KE " + ke_text + energy + ", moving " + moving,
                               "max KE " + ke_text + ", moving " + moving}) {
    title = t;
    if (static_cast<int>(title.size()) + 2 <= box.w - 4) break;
  }
  std::string footer;
  if (!samples.empty())
    footer = "dyn. time 0 .. " + format_number(samples.back().time) + unit_suffix(s.units, "time");
  draw_box(buf, box, title, g, footer);
  if (in.h < 4) return;
  constexpr int kSafetyRows = 2;
  const ChartRows rows = chart_rows(in.h);
  const int fs_top = in.y + in.h - kSafetyRows;
  int y = in.y;
  buf.text(in.x, y, "KE", kLabelStyle, kLabel, !g.unicode);
  bars(buf, in.x + kLabel, y, rows.kinetic_energy, ke, ke_max, {Role::kChartKe, kNone}, g);
  y += rows.kinetic_energy;
  buf.text(in.x, y, "mov", kLabelStyle, kLabel, !g.unicode);
  bars(buf, in.x + kLabel, y++, 1, mov, mov_max, {Role::kChartMoving, kNone}, g);
  // The slower series, each on 0 .. its largest value of the run so far; a column no frame saw
  // (friction is noted per frame, as the FS) shows the one before.
  auto series = [&](const char* label, auto value, Style style) {
    std::vector<double> v;
    double max = 0, last = 0;
    for (const auto& c : cols) {
      const double x = value(c);
      if (!std::isnan(x)) last = x;
      v.push_back(last);
      max = std::max(max, last);
    }
    buf.text(in.x, y, label, kLabelStyle, kLabel, !g.unicode);
    bars(buf, in.x + kLabel, y++, 1, v, max, style, g);
  };
  if (rows.rain)
    series("rain", [](const Sample& c) { return c.rain_intensity; }, {Role::kInfo, kNone});
  if (rows.water) series("wat", [](const Sample& c) { return c.water; }, {Role::kWater3, kNone});
  if (rows.friction)
    series("mu_s", [](const Sample& c) { return c.friction; }, {Role::kChartSafety, kNone});
  buf.text(in.x, fs_top, "FS>1", kLabelStyle, kLabel, !g.unicode);
  buf.text(in.x, fs_top + 1, " <1", kLabelStyle, kLabel, !g.unicode);
  // The least FS on its fixed scale; 1 is the boundary between the two rows. A column no frame
  // saw (the FS is noted per frame, see History) shows the one before: the FS changes slowly.
  constexpr int kEighths = 8 * kSafetyRows;
  double fs = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t c = 0; c < cols.size(); ++c) {
    if (!std::isnan(cols[c].min_safety)) fs = cols[c].min_safety;
    if (std::isnan(fs)) continue;
    const double level = (fs - kChartSafetyLow) / (kChartSafetyHigh - kChartSafetyLow) * kEighths;
    const int eighths =
        std::clamp(static_cast<int>(std::lround(std::min(level, 1e9))), 1, kEighths);
    const Style style = fs < 1 ? Style{Role::kBad, kBold} : Style{Role::kChartSafety, kNone};
    for (int r = 0; r < kSafetyRows; ++r) {  // r counts from the bottom
      const int part = std::clamp(eighths - 8 * r, 0, 8);
      if (part > 0)
        buf.put(in.x + kLabel + static_cast<int>(c), fs_top + kSafetyRows - 1 - r,
                g.bars[static_cast<std::size_t>(part)], style);
    }
  }
}

std::vector<std::string> wrap_text(std::string_view text, int width, int indent) {
  std::vector<std::string> out;
  if (width <= indent) return out;
  std::size_t start = 0;
  while (start <= text.size()) {  // hard line breaks first (tracebacks are multi-line)
    const std::size_t nl = text.find('\n', start);
    const std::u32string line = decode_utf8(text.substr(start, nl == std::string_view::npos ? text.npos : nl - start));
    std::size_t pos = 0;
    bool first = true;
    do {
      const std::size_t room = static_cast<std::size_t>(first && out.empty() ? width : width - indent);
      std::size_t len = std::min(room, line.size() - pos);
      if (pos + len < line.size()) {  // break at the last space that fits, if any
        const std::size_t space = line.rfind(U' ', pos + len);
        if (space != std::u32string::npos && space > pos) len = space - pos;
      }
      std::string piece = encode_utf8(line.substr(pos, len));
      out.push_back(out.empty() ? piece : std::string(static_cast<std::size_t>(indent), ' ') + piece);
      pos += len;
      while (pos < line.size() && line[pos] == U' ') ++pos;
      first = false;
    } while (pos < line.size());
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  return out;
}

void draw_log(CellBuffer& buf, const Rect& box, const std::vector<LogEntry>& log, const Glyphs& g,
              std::size_t older, std::size_t newer) {
  const Rect in = box.inner();
  // Newest at the bottom; walk back from the newest entry until the pane is full.
  std::size_t drawn = 0;
  int y = in.y + in.h - 1;
  for (auto it = log.rbegin(); it != log.rend() && y >= in.y && !in.empty(); ++it, ++drawn) {
    const LogEntry& e = *it;
    char mark = '-';
    Style style{Role::kInfo, kNone};
    switch (e.kind) {
      case LogEntry::Kind::kInfo: break;
      case LogEntry::Kind::kScript: mark = '>'; style = {Role::kScript, kNone}; break;
      case LogEntry::Kind::kEvent: mark = '*'; style = {Role::kEvent, kNone}; break;
      case LogEntry::Kind::kWarning: mark = '!'; style = {Role::kWarn, kNone}; break;
      case LogEntry::Kind::kError: mark = '!'; style = {Role::kError, kBold}; break;
      case LogEntry::Kind::kDetail: mark = '.'; break;
    }
    std::string line(1, mark);
    line += ' ';
    line += format_number(e.rain_time);
    line += ' ';
    line += e.text;
    const auto rows = wrap_text(line, in.w, 4);
    for (auto r = rows.rbegin(); r != rows.rend() && y >= in.y; ++r, --y)
      buf.text(in.x, y, *r, style, in.w, !g.unicode);
  }
  // Scrolled back: say how much is above and below, so nobody mistakes it for the live log.
  std::string title = "log", footer;
  if (newer > 0) {
    const std::size_t above = older + (log.size() - std::min(drawn, log.size()));
    title += (g.unicode ? "  \u2191 " : "  ^ ") + std::to_string(above) + " older";
    footer = (g.unicode ? "\u2193 " : "v ") + std::to_string(newer) + " newer, End: live";
  }
  draw_box(buf, box, title, g, footer);
}

Rect log_overlay_rect(const Layout& layout) {
  const int top = layout.header.y + layout.header.h;
  return {0, top, layout.width, std::max(0, layout.footer.y - top)};
}

void draw_log_overlay(CellBuffer& buf, const Layout& layout, const RunInfo& run, const Glyphs& g) {
  const Rect box = log_overlay_rect(layout);
  buf.fill(box, U' ', {Role::kOverlay, kNone});
  draw_log(buf, box, run.log, g, run.log_older, run.log_newer);
}

void draw_footer(CellBuffer& buf, const Rect& r, const UiState& ui, const Glyphs& g) {
  buf.fill(r, U' ', {});
  if (ui.command.active()) {
    buf.text(r.x, r.y, ":", {Role::kTitle, kBold}, 1);
    const std::u32string& text = ui.command.text();
    const int room = r.w - 2;
    // Keep the cursor visible: scroll the line left when it gets long.
    const int offset = std::max(0, ui.command.cursor() - room + 1);
    for (int k = 0; k + offset < static_cast<int>(text.size()) && k < room; ++k) {
      char32_t cp = text[static_cast<std::size_t>(k + offset)];
      if (!g.unicode && cp > 0x7E) cp = U'?';
      buf.put(r.x + 1 + k, r.y, cp, {Role::kDefault, kNone});
    }
    const int cx = r.x + 1 + ui.command.cursor() - offset;
    const char32_t under = ui.command.cursor() < static_cast<int>(text.size())
                               ? text[static_cast<std::size_t>(ui.command.cursor())] : U' ';
    buf.put(cx, r.y, under, {Role::kDefault, kReverse});
    return;
  }
  // In the order a lesson needs them; those that do not fit whole are left to `?`.
  static constexpr std::string_view kHints[] = {
      "q quit", "? help",  "space pause", "N next avalanche", "r rain", "F fork", "I/i rain I", "A/a slope", "v view",
      "e export", "+/- speed", ". step", ": lua", "L log",    "f follow",  "z/Z zoom",
      "hjkl pan", "R reload"};
  std::string hints;
  for (std::string_view hint : kHints) {
    if (ui.lanes && hint == "F fork") hint = "X close B";
    if (static_cast<int>(hints.size() + 2 + hint.size()) <= r.w) (hints += "  ") += hint;
  }
  buf.text(r.x, r.y, hints.substr(1), kLabelStyle, r.w, !g.unicode);
}


std::string follow_line(const Snapshot& s, int i) {
  if (i < 0 || i >= s.size()) return "";
  std::string out(1, '#');
  out += std::to_string(i);
  if (!s.on_slope(i)) return out + " has left the slope";
  const auto k = static_cast<std::size_t>(i);
  if (s.status[k] == engine::ParticleStatus::kMoving) {
    // Sliding, it is held back by dynamic friction (Eq. 11); the static FS (Eq. 2) decides only
    // when a resting particle starts, so none is shown for a mover.
    out += " moving |v| " + format_number(s.speed(i)) + ", mu_d governs (no static FS)";
  } else {
    const Real inf = std::numeric_limits<Real>::infinity();
    out += " at rest FS " +
           (s.safety[k] == inf ? std::string("none (no load)") : format_number(s.safety[k]));
    out += ", inf-slope FS " + (s.infinite_slope_safety[k] == inf
                                    ? std::string("flat")
                                    : format_number(s.infinite_slope_safety[k]));
  }
  if (s.has_water_capacity) {
    out +=
        " S " + format_number(s.saturation[k]) + " r_u " + format_number(s.pore_pressure_ratio[k]);
  } else {
    out += " w/m " + format_number(s.water_ratio[k]);
  }
  char pos[64];
  std::snprintf(pos, sizeof pos, " (%.1f, %.1f)", s.x[k], s.y[k]);
  return out + pos;
}

}  // namespace rainslide::tui
