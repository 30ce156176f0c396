// Colours per role for each colour tier (256, 8, none) and how the tier is chosen.
#pragma once

#include <cstdint>

#include "tui/cell_buffer.hpp"

namespace rainslide::tui {

enum class ColourTier { kNone, k8, k256 };

// Foreground colours (xterm-256 index; curses COLOR_* 0..7; -1 = terminal default) and the
// attributes that stand in for colour when there is none.
struct RoleColours {
  short fg256 = -1;
  short fg8 = -1;
  std::uint8_t mono_attrs = kNone;  // Attr bits, no-colour tier only
};
RoleColours role_colours(Role role);

// NO_COLOR (set and not empty, see no-color.org) wins; then what the terminal offers.
ColourTier choose_tier(bool has_colours, int colours, const char* no_color_env);

}  // namespace rainslide::tui
