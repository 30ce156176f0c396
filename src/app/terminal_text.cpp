// Escaping of control characters in headless output (the live view filters its own).
#include "app/terminal_text.hpp"

namespace rainslide::app {
namespace {

void put_escaped(std::string& out, unsigned char byte) {
  constexpr char kHex[] = "0123456789abcdef";
  out += "\\x";
  out += kHex[byte >> 4];
  out += kHex[byte & 15];
}

}  // namespace

// Bytes in the UTF-8 sequence that starts text[k] (0 when none starts there: a stray
// continuation byte, a bad lead byte, a truncated or overlong sequence).
std::size_t utf8_length(std::string_view text, std::size_t k) {
  const auto byte = static_cast<unsigned char>(text[k]);
  const std::size_t length = byte >= 0xc2 && byte <= 0xdf   ? 2
                             : byte >= 0xe0 && byte <= 0xef ? 3
                             : byte >= 0xf0 && byte <= 0xf4 ? 4
                                                            : 0;
  if (length == 0 || k + length > text.size()) return 0;
  for (std::size_t j = 1; j < length; ++j)
    if ((static_cast<unsigned char>(text[k + j]) & 0xc0) != 0x80) return 0;
  const auto second = static_cast<unsigned char>(text[k + 1]);
  if ((byte == 0xe0 && second < 0xa0) || (byte == 0xf0 && second < 0x90) ||
      (byte == 0xf4 && second > 0x8f))
    return 0;  // overlong, or beyond U+10FFFF
  return length;
}

std::string escape_controls(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t k = 0; k < text.size();) {
    const auto byte = static_cast<unsigned char>(text[k]);
    if (byte < 0x80) {
      if ((byte < 0x20 && byte != '\n' && byte != '\t') || byte == 0x7f)
        put_escaped(out, byte);
      else
        out += text[k];
      ++k;
      continue;
    }
    const std::size_t length = utf8_length(text, k);
    // U+0080-U+009F (C2 80-9F) are the C1 controls (U+009B is CSI); a byte outside any UTF-8
    // sequence may be one to a terminal not in UTF-8 mode.
    const bool c1 = length == 2 && byte == 0xc2 && static_cast<unsigned char>(text[k + 1]) <= 0x9f;
    if (length == 0 || c1) {
      const std::size_t bytes = length == 0 ? 1 : length;
      for (std::size_t j = 0; j < bytes; ++j)
        put_escaped(out, static_cast<unsigned char>(text[k + j]));
      k += bytes;
    } else {
      out.append(text.substr(k, length));
      k += length;
    }
  }
  return out;
}

}  // namespace rainslide::app
