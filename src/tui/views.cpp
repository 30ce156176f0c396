// Views of the map: bins, glyphs and legends. Colour always comes with a distinct glyph.
#include "tui/views.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "engine/units.hpp"

namespace rainslide::tui {

const ViewInfo& view_info(View view) {
  for (const auto& v : kViews)
    if (v.view == view) return v;
  return kViews[0];
}

std::string_view view_name(View view) { return view_info(view).name; }

View next_view(View view) { return static_cast<View>((static_cast<int>(view) + 1) % kViewCount); }
View previous_view(View view) {
  return static_cast<View>((static_cast<int>(view) + kViewCount - 1) % kViewCount);
}

int fixed_bin(Real value, std::span<const Real> edges) {
  int bin = 0;
  for (Real e : edges) bin += value >= e;  // NaN compares false: class 0
  return bin;
}

int saturation_bin(Real saturation) { return fixed_bin(saturation, kSaturationEdges); }
int water_decade_bin(Real water_ratio) { return fixed_bin(water_ratio, kWaterDecadeEdges); }
int pore_pressure_bin(Real ratio) { return fixed_bin(ratio, kPorePressureEdges); }
int safety_bin(Real safety) {
  if (safety == std::numeric_limits<Real>::infinity()) return kSafetyFlat;
  return fixed_bin(safety, kSafetyEdges);
}

char32_t level_glyph(const Glyphs& g, int bin) {
  return g.levels[static_cast<std::size_t>(std::clamp(bin, 0, 5))];
}
Style level_style(int bin) {
  return {static_cast<Role>(static_cast<int>(Role::kWater0) + std::clamp(bin, 0, 5)), kNone};
}
char32_t safety_glyph(const Glyphs& g, int bin) {
  if (bin == kSafetyFlat) return g.flat;
  return g.safety[static_cast<std::size_t>(std::clamp(bin, 0, 6))];
}
Style safety_style(int bin) {
  if (bin == kSafetyFlat) return {Role::kFlat, kDim};
  const int k = std::clamp(bin, 0, 6);
  return {static_cast<Role>(static_cast<int>(Role::kSafety0) + k), k <= 2 ? kBold : kNone};
}

ViewScale view_scale(View view, const Snapshot& s) {
  switch (view) {
    case View::kFriction: return {1 - s.friction_spread, 1 + s.friction_spread};
    case View::kCohesion: return {s.cohesion_low, s.cohesion_low + s.cohesion_noise};
    default: return {};
  }
}

int ramp_bin(Real value, const ViewScale& scale) {
  if (!(scale.hi > scale.lo)) return 2;  // uniform field: the middle glyph
  const int bin = static_cast<int>(std::floor(5 * (value - scale.lo) / (scale.hi - scale.lo)));
  return std::clamp(bin, 0, 4);
}

int density_bin(Real relative) {
  for (int k = 0; k < 4; ++k)
    if (relative < kDensityEdges[k]) return k;
  return 4;
}

Role ramp_role(int bin) { return static_cast<Role>(static_cast<int>(Role::kRamp0) + std::clamp(bin, 0, 4)); }

char32_t moving_glyph(const Glyphs& glyphs, Real vx, Real vy, Real speed) {
  // Screen angle: x to the right, y downwards, so atan2(vy, vx) turns clockwise on screen.
  const Real angle = std::atan2(vy, vx);
  int sector = static_cast<int>(std::lround(angle / (std::numbers::pi / 4)));
  sector = ((sector % 8) + 8) % 8;
  return speed >= kFastSpeed ? glyphs.moving_fast[sector] : glyphs.moving_slow[sector];
}

std::string format_number(Real value) {
  char buf[32];
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  const Real a = std::fabs(value);
  if (a == 0) return "0";
  if (a >= 1e-2 && a < 1e5) {
    const int decimals = a >= 100 ? 0 : (a >= 10 ? 1 : (a >= 1 ? 2 : 3));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  } else {
    std::snprintf(buf, sizeof buf, "%.2e", value);
  }
  return buf;
}

namespace {

// Highest bin first; `prefix` names the quantity binned ("f " for the friction factor).
std::vector<LegendEntry> ramp_legend(const Glyphs& g, const ViewScale& scale,
                                     std::string_view prefix) {
  std::vector<LegendEntry> out;
  const Real width = (scale.hi - scale.lo) / 5;
  for (int bin = 4; bin >= 0; --bin) {
    std::string text(prefix);
    if (!(scale.hi > scale.lo)) {
      if (bin != 2) continue;
      text += "all " + format_number(scale.lo) + " (uniform)";
    } else {
      text += format_number(scale.lo + bin * width) + " .. " +
              format_number(scale.lo + (bin + 1) * width);
    }
    const std::string brief =
        scale.hi > scale.lo ? format_number(scale.lo + bin * width) + ".." +
                                  format_number(scale.lo + (bin + 1) * width)
                            : "all " + format_number(scale.lo);
    out.push_back({g.ramp[bin], {ramp_role(bin), kNone}, text, brief});
  }
  return out;
}

// An edge as written in a legend: as few digits as it needs ("0.2", "1.25", "100").
std::string edge_text(Real edge) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", edge);
  return buf;
}

// The range of class k of a fixed scale: "< e0", "e0 .. e1", ..., ">= e_last"; with a floor
// (a value that cannot go lower, e.g. 0) the first class reads "floor .. e0".
std::string class_range(std::span<const Real> edges, int k, const char* floor) {
  const auto n = static_cast<int>(edges.size());
  if (k == 0)
    return floor ? std::string(floor) + " .. " + edge_text(edges[0]) : "< " + edge_text(edges[0]);
  if (k >= n) return ">= " + edge_text(edges[static_cast<std::size_t>(n - 1)]);
  return edge_text(edges[static_cast<std::size_t>(k - 1)]) + " .. " +
         edge_text(edges[static_cast<std::size_t>(k)]);
}

std::string with_note(std::string range, std::string_view note) {
  if (note.empty()) return range;
  return range + ": " + std::string(note);
}

// The unit of a force in the legend ("" in the paper's unnamed units).
std::string unit_note(engine::Units units) {
  if (units != engine::Units::kCgs) return "";
  std::string out(" [");
  out += engine::unit_label(units, "force");
  out.push_back(']');
  return out;
}

// The water and pore-pressure scales: six classes, highest (wettest) first.
void level_legend(std::vector<LegendEntry>& out, const Glyphs& g, std::span<const Real> edges,
                  const char* floor, const std::array<std::string_view, 6>& notes) {
  for (int bin = 5; bin >= 0; --bin)
    out.push_back(
        {level_glyph(g, bin), level_style(bin),
         with_note(class_range(edges, bin, floor), notes[static_cast<std::size_t>(bin)]),
         class_range(edges, bin, floor)});
}

// The factor-of-safety scale: lowest (fails) first, then flat ground and the movers.
void safety_legend(std::vector<LegendEntry>& out, const Glyphs& g,
                   const std::array<std::string_view, 7>& notes, std::string_view flat) {
  for (int bin = 0; bin <= 6; ++bin)
    out.push_back(
        {safety_glyph(g, bin), safety_style(bin),
         with_note(class_range(kSafetyEdges, bin, nullptr), notes[static_cast<std::size_t>(bin)]),
         class_range(kSafetyEdges, bin, nullptr)});
  out.push_back(
      {safety_glyph(g, kSafetyFlat), safety_style(kSafetyFlat), std::string(flat), "flat"});
  out.push_back(
      {g.moving_slow[0], {Role::kMovingSlow, kBold}, "moving: no static FS", "moving"});
}

}  // namespace

std::vector<LegendEntry> legend(View view, const Snapshot& s, const ViewScale& scale,
                                const Glyphs& g, bool following) {
  std::vector<LegendEntry> out;
  switch (view) {
    case View::kState:
      out.push_back({g.resting, {Role::kResting, kNone}, "at rest (held by friction)", "at rest"});
      out.push_back(
          {g.resting_sparse, {Role::kResting, kNone}, "at rest, sparse (< half)", "sparse"});
      out.push_back({g.moving_slow[0], {Role::kMovingSlow, kBold},
                     "moving (arrow: heading)", "moving"});
      out.push_back({g.moving_fast[0], {Role::kMovingFast, kBold},
                     "moving fast, |v| >= " + std::to_string(static_cast<int>(kFastSpeed)),
                     "fast"});
      break;
    case View::kWater:
      if (s.has_water_capacity) {
        out.push_back({U' ', {}, "saturation S = water/capacity:"});
        level_legend(out, g, kSaturationEdges, "0", {"", "", "", "", "", "saturated, runs off"});
      } else {
        out.push_back({U' ', {}, "w/m, unbounded (a decade each):"});
        level_legend(out, g, kWaterDecadeEdges, nullptr, {"", "", "", "", "", ""});
      }
      break;
    case View::kPorePressure:
      out.push_back({U' ', {}, "r_u = u / sigma_n at the base"});
      out.push_back({U' ',
                     {},
                     s.has_water_capacity ? "(slip surface), lags the water:"
                                          : "(unbounded water: stays 0):"});
      level_legend(out, g, kPorePressureEdges, "0", {"", "", "", "", "", "near saturated"});
      break;
    case View::kInfiniteSlopeSafety:
      out.push_back({U' ', {}, "the ground alone, no contacts:"});
      safety_legend(out, g,
                    {"neighbours hold it", "neighbours hold it", "just holds", "", "", "", "safe"},
                    "flat runout: no slope");
      break;
    case View::kSafety:
      out.push_back({U' ', {}, "Eq. 2 with the contact forces:"});
      safety_legend(out, g, {"slides", "slides", "just holds", "", "", "", "safe"},
                    "nothing pushes (flat, alone)");
      break;
    case View::kFriction:
      out.push_back({U' ', {}, "mu_s f, mu_s " + format_number(s.static_friction_base) + " now:"});
      for (auto& e : ramp_legend(g, scale, "f ")) out.push_back(std::move(e));
      break;
    case View::kCohesion:
      out.push_back({U' ', {}, "c' = c + noise u" + unit_note(s.units) + ":"});
      for (auto& e : ramp_legend(g, scale, "")) out.push_back(std::move(e));
      break;
    case View::kDensity: {
      out.push_back({U' ', {}, "particles per area / initial:"});
      const char* labels[5] = {"< 0.5: thinned", "0.5 .. 0.9", "0.9 .. 1.1: as built",
                               "1.1 .. 1.5", ">= 1.5: piled up"};
      const char* briefs[5] = {"< 0.5", "0.5..0.9", "0.9..1.1", "1.1..1.5", ">= 1.5"};
      for (int bin = 4; bin >= 0; --bin)
        out.push_back({g.ramp[bin], {ramp_role(bin), kNone}, labels[bin], briefs[bin]});
      break;
    }
  }
  if (view == View::kFriction || view == View::kCohesion)
    out.push_back({U' ', {}, "bright: particles on it; dim: bare"});
  if (following) {
    out.push_back({g.follow, {Role::kFollow, kBold | kReverse}, "followed particle", "followed"});
    out.push_back({g.track, {Role::kTrack, kBold}, "its track", "track"});
  }
  if (s.toe >= 0) out.push_back({g.toe, {Role::kToe, kDim}, "toe: runout zone beyond", "toe"});
  return out;
}

std::string legend_note(View view, const Snapshot& s) {
  switch (view) {  // at most 24 characters: the border of the narrowest legend box
    case View::kWater:
      return s.has_water_capacity ? "fixed bins, mean/cell" : "fixed decades, mean/cell";
    case View::kPorePressure:
      return "fixed bins, mean/cell";
    case View::kInfiniteSlopeSafety:
      return "TRIGRS, fixed, min/cell";
    case View::kSafety:
      return "fixed bins, min/cell";
    case View::kFriction:
    case View::kCohesion:
      return "fixed: the field's range";
    case View::kDensity:
      return "fixed bins, site areas";
    default:
      return "";
  }
}

}  // namespace rainslide::tui
