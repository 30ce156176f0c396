// The map's views (what glyph and colour mean) and their legends.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "tui/cell_buffer.hpp"
#include "tui/glyphs.hpp"
#include "tui/snapshot.hpp"

namespace rainslide::tui {

enum class View { kState, kWater, kSafety, kFriction, kCohesion, kDensity };
constexpr int kViewCount = 6;

std::string_view view_name(View view);  // e.g. "at rest / moving"
View next_view(View view);
View previous_view(View view);

// [length/time] at or above this a moving particle is drawn with the "fast" glyph.
constexpr Real kFastSpeed = 3.0;
// Below this density relative to the initial grid a resting cell gets the "sparse" glyph.
constexpr Real kSparseDensity = 0.5;
// Factor-of-safety bin edges (low = about to go): < 1.05, < 1.2, < 1.5, < 2, >= 2.
constexpr std::array<Real, 4> kSafetyEdges{1.05, 1.2, 1.5, 2.0};
// Density bin edges relative to the initial density 1 / spacing^2 (0 is drawn as empty).
constexpr std::array<Real, 4> kDensityEdges{0.5, 0.9, 1.1, 1.5};

// Value range of an auto-scaled view (water, friction, cohesion) over the current snapshot,
// split into five equal bins. lo == hi when the field is uniform.
struct ViewScale {
  Real lo = 0, hi = 1;
};
ViewScale view_scale(View view, const Snapshot& snapshot);

// Bin 0..4 of a value: equal bins over [lo, hi] (values outside go to the end bins).
int ramp_bin(Real value, const ViewScale& scale);
// Bin 0..4 of a factor of safety, 4 = about to go (lowest).
int safety_bin(Real safety);
// Bin 0..4 of a relative density > 0.
int density_bin(Real relative_density);
Role ramp_role(int bin);

// Glyph of a moving particle: one of 8 directions of its velocity on the screen, slow or fast.
char32_t moving_glyph(const Glyphs& glyphs, Real vx, Real vy, Real speed);

struct LegendEntry {
  char32_t glyph;
  Style style;
  std::string text;
};
std::vector<LegendEntry> legend(View view, const Snapshot& snapshot, const ViewScale& scale,
                                const Glyphs& glyphs, bool following);

// Compact number for narrow panes: 3 significant digits, exponent when needed ("1.23e-04").
std::string format_number(Real value);

}  // namespace rainslide::tui
