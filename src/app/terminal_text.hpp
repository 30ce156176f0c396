// Text from scenarios and files made safe to print on a terminal: no control sequence gets through.
#pragma once

#include <string>
#include <string_view>

namespace rainslide::app {

// `text` with every C0 control but \n and \t, DEL, the C1 controls U+0080-U+009F and every
// byte that is not part of valid UTF-8 (a raw 0x9b is CSI to a terminal not in UTF-8 mode)
// written as a visible \xHH per byte, so say("\27]52;c;...") or an error message cannot set the
// title, write the clipboard or clear the screen of the terminal a headless run prints to.
// Printable UTF-8 passes as is.
std::string escape_controls(std::string_view text);

}  // namespace rainslide::app
