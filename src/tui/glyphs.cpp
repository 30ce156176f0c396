// The two glyph tables. Every glyph is single-width, and states differ by glyph, not only colour.
#include "tui/glyphs.hpp"

namespace rainslide::tui {

const Glyphs& unicode_glyphs() {
  static const Glyphs g{
      true,
      U'─', U'│', U'┌', U'┐', U'└', U'┘',
      U'●', U'•',
      {U'→', U'↘', U'↓', U'↙', U'←', U'↖', U'↑', U'↗'},
      {U'⇒', U'⇘', U'⇓', U'⇙', U'⇐', U'⇖', U'⇑', U'⇗'},
      U'@', U'∘',  // the track: a glyph no scale uses
      {U'·', U'░', U'▒', U'▓', U'█'},
      {U'·', U'░', U'▒', U'▓', U'█', U'≈'},
      {U'█', U'▓', U'▒', U'░', U'=', U'-', U'·'},
      U'_',
      U'┊',
      {U' ', U'▁', U'▂', U'▃', U'▄', U'▅', U'▆', U'▇', U'█'},
  };
  return g;
}

const Glyphs& ascii_glyphs() {
  static const Glyphs g{
      false,
      U'-', U'|', U'+', U'+', U'+', U'+',
      U'o', U',',
      {U'>', U'\\', U'v', U'/', U'<', U'\\', U'^', U'/'},
      {U'M', U'M', U'M', U'M', U'M', U'M', U'M', U'M'},
      U'@', U'`',  // the track: a glyph no scale uses
      {U'.', U':', U'+', U'*', U'#'},
      {U'.', U':', U'+', U'*', U'#', U'~'},
      {U'#', U'X', U'*', U'+', U'=', U'-', U'.'},
      U'_',
      U':',
      {U' ', U'_', U'_', U'.', U'.', U'o', U'o', U'O', U'#'},
  };
  return g;
}

}  // namespace rainslide::tui
