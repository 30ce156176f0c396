// The map's views (what glyph and colour mean) and their legends.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tui/cell_buffer.hpp"
#include "tui/glyphs.hpp"
#include "tui/snapshot.hpp"

namespace rainslide::tui {

// In cycling order, which follows the causal chain: water, then the pore pressure it builds,
// then the ground's factor of safety, then the particle's (with its neighbours' forces).
enum class View {
  kState,
  kWater,
  kPorePressure,
  kInfiniteSlopeSafety,
  kSafety,
  kFriction,
  kCohesion,
  kDensity
};
constexpr int kViewCount = 8;

// What a view is called and how to read it: one row feeds the map's title and caption, the
// legend's title, the `?` help and (a test holds them equal) docs/classroom.md.
struct ViewInfo {
  View view;
  std::string_view name;     // e.g. "at rest / moving"
  std::string_view caption;  // one line: what the view shows and how to read it (ASCII)
  std::string_view brief;    // the caption in at most kBriefCaption characters (narrow maps)
};
constexpr int kBriefCaption = 24;  // the bottom border of the narrowest map (60 columns)
constexpr std::array<ViewInfo, kViewCount> kViews{{
    {View::kState, "at rest / moving",
     "what holds and what slides: dots rest, arrows move (heading; double: fast)",
     "dots rest, arrows slide"},
    {View::kWater, "water content",
     "water each particle holds on fixed bins: denser is wetter, the top bin saturated",
     "water: denser is wetter"},
    {View::kPorePressure, "pore pressure r_u",
     "r_u = water pressure / normal stress at the slip surface: it takes friction away",
     "r_u: denser weakens more"},
    {View::kInfiniteSlopeSafety, "infinite-slope FS",
     "FS of the ground alone = resisting / driving force, no contacts; below 1 it would fail",
     "ground FS; below 1 fails"},
    {View::kSafety, "particle FS (Eq. 2)",
     "FS = resisting / driving force with the contact forces; below 1 it slides",
     "FS: below 1 it slides"},
    {View::kFriction, "static friction field",
     "local mu_s = mu_s f: the quenched factor f, fixed bins over its range 1 -/+ spread",
     "friction factor f, fixed"},
    {View::kCohesion, "cohesion field",
     "local cohesion c' = c + noise u, fixed bins over its range c .. c + noise",
     "cohesion c', fixed bins"},
    {View::kDensity, "particle density",
     "particles per area / the initial lattice's: 1 as built, less thinned, more piled up",
     "density / as built (1)"},
}};
const ViewInfo& view_info(View view);
std::string_view view_name(View view);  // view_info(view).name
View next_view(View view);
View previous_view(View view);

// [length/time] at or above this a moving particle is drawn with the "fast" glyph.
constexpr Real kFastSpeed = 3.0;
// Below this density relative to the initial grid a resting cell gets the "sparse" glyph.
constexpr Real kSparseDensity = 0.5;
// The density view leaves a cell blank below this (a neighbour's site grazing it).
constexpr Real kDensityShown = 0.05;
// Density bin edges relative to the initial density 1 / spacing^2 (0 is drawn as empty).
constexpr std::array<Real, 4> kDensityEdges{0.5, 0.9, 1.1, 1.5};

// Fixed scales: the same value gets the same glyph in every frame of every run, whatever the
// other particles hold, so a change on the map is a change on the slope. A value lands in the
// class of the number of edges at or below it: class 0 below the first edge, the last class at
// or above the last edge.
//
// Saturation S = water / capacity in [0, 1]; S >= kSaturated counts as saturated (drainage keeps
// a soaked particle a hair below 1 between two showers).
constexpr Real kSaturated = 0.99;
constexpr std::array<Real, 5> kSaturationEdges{0.2, 0.4, 0.6, 0.8, kSaturated};
// w/m without a capacity (the "paper" reading: water grows without bound, ~ e^(t/200) - 1 at
// I = 1): one class a decade; the paper's first avalanches come at w/m in the hundreds.
constexpr std::array<Real, 5> kWaterDecadeEdges{0.1, 1, 10, 100, 1000};
// Pore pressure ratio r_u: 0.1 steps; a saturated soil reaches saturated_pore_pressure_ratio
// (0.52 by default), the top class.
constexpr std::array<Real, 5> kPorePressureEdges{0.1, 0.2, 0.3, 0.4, 0.5};
// Factor of safety, both kinds, diverging at 1: two classes below (fails), five above.
constexpr std::array<Real, 6> kSafetyEdges{0.9, 1.0, 1.1, 1.25, 1.5, 2.0};
constexpr int kSafetyFlat = 7;  // the class of +inf: flat ground, nothing drives

// Class 0 .. edges.size() of a value on a fixed scale (NaN: class 0).
int fixed_bin(Real value, std::span<const Real> edges);
int saturation_bin(Real saturation);     // 0 .. 5, 5 = saturated
int water_decade_bin(Real water_ratio);  // 0 .. 5, one decade of w/m each
int pore_pressure_bin(Real ratio);       // 0 .. 5
int safety_bin(Real safety);             // 0 .. 6 (0: < 0.9, 6: >= 2), kSafetyFlat for +inf
// Glyph and style of each class.
char32_t level_glyph(const Glyphs& glyphs, int bin);
Style level_style(int bin);
char32_t safety_glyph(const Glyphs& glyphs, int bin);
Style safety_style(int bin);

// The fixed range of the quenched friction and cohesion fields, from the parameters (the
// fields are drawn uniform in it, surface.hpp): the friction factor f in [1 - spread,
// 1 + spread] (relative to mu_s, so Eq. 9's fall of mu_s, common to all cells, leaves the bins
// alone), the cohesion c' in [cohesion, cohesion + noise]. Five equal bins; lo == hi when the
// field is uniform. Other views: {0, 1}, unused.
struct ViewScale {
  Real lo = 0, hi = 1;
};
ViewScale view_scale(View view, const Snapshot& snapshot);

// Bin 0..4 of a value: equal bins over [lo, hi] (values outside go to the end bins).
int ramp_bin(Real value, const ViewScale& scale);
// Bin 0..4 of a relative density > 0.
int density_bin(Real relative_density);
Role ramp_role(int bin);

// Glyph of a moving particle: one of 8 directions of its velocity on the screen, slow or fast.
char32_t moving_glyph(const Glyphs& glyphs, Real vx, Real vy, Real speed);

struct LegendEntry {
  char32_t glyph;  // U' ': a heading line, no symbol
  Style style;
  std::string text;
  std::string brief = {};  // at most 11 characters, for a two-column legend; "": text
};
std::vector<LegendEntry> legend(View view, const Snapshot& snapshot, const ViewScale& scale,
                                const Glyphs& glyphs, bool following);
// A short note for the legend box's bottom border (how cells aggregate, that the scale is
// fixed); "" if none.
std::string legend_note(View view, const Snapshot& snapshot);

// Compact number for narrow panes: 3 significant digits, exponent when needed ("1.23e-04").
std::string format_number(Real value);

}  // namespace rainslide::tui
