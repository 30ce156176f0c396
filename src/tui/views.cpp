// Views of the map: bins, glyphs and legends. Colour always comes with a distinct glyph.
#include "tui/views.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace rainslide::tui {

std::string_view view_name(View view) {
  switch (view) {
    case View::kState: return "at rest / moving";
    case View::kWater: return "water content";
    case View::kSafety: return "factor of safety";
    case View::kFriction: return "static friction field";
    case View::kCohesion: return "cohesion field";
    case View::kDensity: return "particle density";
  }
  return "?";
}

View next_view(View view) { return static_cast<View>((static_cast<int>(view) + 1) % kViewCount); }
View previous_view(View view) {
  return static_cast<View>((static_cast<int>(view) + kViewCount - 1) % kViewCount);
}

ViewScale view_scale(View view, const Snapshot& s) {
  Real lo = std::numeric_limits<Real>::infinity(), hi = -lo;
  auto take = [&](Real v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  switch (view) {
    case View::kWater:
      for (int i = 0; i < s.size(); ++i)
        if (s.on_slope(i)) take(s.water_ratio[i]);
      break;
    case View::kFriction:
      for (Real f : s.surface_friction_factor) take(f * s.static_friction_base);
      break;
    case View::kCohesion:
      for (Real c : s.surface_cohesion) take(c);
      break;
    default:
      return {};
  }
  if (lo > hi) return {};
  return {lo, hi};
}

int ramp_bin(Real value, const ViewScale& scale) {
  if (!(scale.hi > scale.lo)) return 2;  // uniform field: the middle glyph
  const int bin = static_cast<int>(std::floor(5 * (value - scale.lo) / (scale.hi - scale.lo)));
  return std::clamp(bin, 0, 4);
}

int safety_bin(Real safety) {
  for (int k = 0; k < 4; ++k)
    if (safety < kSafetyEdges[k]) return 4 - k;
  return 0;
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

std::vector<LegendEntry> ramp_legend(const Glyphs& g, const ViewScale& scale, std::string_view unit) {
  std::vector<LegendEntry> out;
  const Real width = (scale.hi - scale.lo) / 5;
  for (int bin = 4; bin >= 0; --bin) {
    std::string text;
    if (!(scale.hi > scale.lo)) {
      if (bin != 2) continue;
      text = "all " + format_number(scale.lo);
    } else {
      text = format_number(scale.lo + bin * width) + " .. " + format_number(scale.lo + (bin + 1) * width);
    }
    if (!unit.empty()) text += " " + std::string(unit);
    out.push_back({g.ramp[bin], {ramp_role(bin), kNone}, text});
  }
  return out;
}

}  // namespace

std::vector<LegendEntry> legend(View view, const Snapshot& s, const ViewScale& scale,
                                const Glyphs& g, bool following) {
  std::vector<LegendEntry> out;
  switch (view) {
    case View::kState:
      out.push_back({g.resting, {Role::kResting, kNone}, "at rest (held by friction)"});
      out.push_back({g.resting_sparse, {Role::kResting, kNone}, "at rest, sparse (< half)"});
      out.push_back({g.moving_slow[0], {Role::kMovingSlow, kBold},
                     "moving (arrow: heading)"});
      out.push_back({g.moving_fast[0], {Role::kMovingFast, kBold},
                     "moving fast, |v| >= " + std::to_string(static_cast<int>(kFastSpeed))});
      break;
    case View::kWater:
      out.push_back({U' ', {}, "water w/m (mean per cell):"});
      for (auto& e : ramp_legend(g, scale, "")) out.push_back(std::move(e));
      break;
    case View::kSafety: {
      out.push_back({U' ', {}, "resisting / active (min per cell):"});
      const char* labels[5] = {">= 2: safe", "1.5 .. 2", "1.2 .. 1.5", "1.05 .. 1.2: close",
                               "< 1.05: about to go"};
      for (int bin = 4; bin >= 0; --bin)
        out.push_back({g.ramp[bin], {ramp_role(bin), bin == 4 ? kBold : kNone}, labels[bin]});
      out.push_back({g.moving_slow[0], {Role::kMovingSlow, kBold}, "moving"});
      break;
    }
    case View::kFriction:
      out.push_back({U' ', {}, "local mu_s = Eq. 9 x quenched factor:"});
      for (auto& e : ramp_legend(g, scale, "")) out.push_back(std::move(e));
      break;
    case View::kCohesion:
      out.push_back({U' ', {}, "quenched cohesion c':"});
      for (auto& e : ramp_legend(g, scale, "")) out.push_back(std::move(e));
      break;
    case View::kDensity: {
      out.push_back({U' ', {}, "particles per area / initial:"});
      const char* labels[5] = {"< 0.5: thinned", "0.5 .. 0.9", "0.9 .. 1.1: as built",
                               "1.1 .. 1.5", ">= 1.5: piled up"};
      for (int bin = 4; bin >= 0; --bin) out.push_back({g.ramp[bin], {ramp_role(bin), kNone}, labels[bin]});
      break;
    }
  }
  if (view == View::kFriction || view == View::kCohesion)
    out.push_back({U' ', {}, "bright: particles on it; dim: bare"});
  if (following) {
    out.push_back({g.follow, {Role::kFollow, kBold | kReverse}, "followed particle"});
    out.push_back({g.track, {Role::kTrack, kBold}, "its track"});
  }
  if (s.toe >= 0) out.push_back({g.toe, {Role::kToe, kDim}, "toe: runout zone beyond"});
  return out;
}

}  // namespace rainslide::tui
