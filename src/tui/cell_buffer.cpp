// The off-screen cell buffer and the UTF-8 conversions it needs.
#include "tui/cell_buffer.hpp"

#include <algorithm>

namespace rainslide::tui {

std::u32string decode_utf8(std::string_view text) {
  std::u32string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const auto b0 = static_cast<unsigned char>(text[i]);
    int extra = 0;
    char32_t cp = 0;
    if (b0 < 0x80) {
      cp = b0;
    } else if ((b0 & 0xE0) == 0xC0) {
      extra = 1;
      cp = b0 & 0x1F;
    } else if ((b0 & 0xF0) == 0xE0) {
      extra = 2;
      cp = b0 & 0x0F;
    } else if ((b0 & 0xF8) == 0xF0) {
      extra = 3;
      cp = b0 & 0x07;
    } else {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    if (i + static_cast<std::size_t>(extra) >= text.size()) {  // truncated sequence
      out.push_back(U'\uFFFD');
      break;
    }
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      if ((b & 0xC0) != 0x80) {
        ok = false;
        break;
      }
      cp = (cp << 6) | (b & 0x3F);
    }
    if (!ok) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

std::string encode_utf8(std::u32string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char32_t cp : text) {
    if (cp < 0x80) {
      out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }
  return out;
}

void CellBuffer::resize(int width, int height) {
  width_ = std::max(0, width);
  height_ = std::max(0, height);
  cells_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), Cell{});
}

void CellBuffer::clear() { std::fill(cells_.begin(), cells_.end(), Cell{}); }

const Cell& CellBuffer::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return blank_;
  return cells_[static_cast<std::size_t>(y) * width_ + x];
}

void CellBuffer::put(int x, int y, char32_t glyph, Style style) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  cells_[static_cast<std::size_t>(y) * width_ + x] = {glyph, style};
}

void CellBuffer::fill(const Rect& rect, char32_t glyph, Style style) {
  for (int y = rect.y; y < rect.y + rect.h; ++y)
    for (int x = rect.x; x < rect.x + rect.w; ++x) put(x, y, glyph, style);
}

int CellBuffer::text(int x, int y, std::string_view utf8, Style style, int max_width,
                     bool ascii_only) {
  const std::u32string cps = decode_utf8(utf8);
  const int limit = max_width < 0 ? width_ - x : max_width;
  int written = 0;
  for (char32_t cp : cps) {
    if (written >= limit) break;
    if (cp < 0x20 || cp == 0x7F) cp = U' ';  // control characters never reach the terminal
    if (ascii_only && cp > 0x7E) cp = U'?';
    put(x + written, y, cp, style);
    ++written;
  }
  return written;
}

std::string CellBuffer::row_text(int y, int x, int w) const {
  std::u32string cps;
  const int end = w < 0 ? width_ : std::min(width_, x + w);
  for (int c = x; c < end; ++c) cps.push_back(at(c, y).glyph);
  return encode_utf8(cps);
}

bool CellBuffer::contains(std::string_view utf8) const {
  for (int y = 0; y < height_; ++y)
    if (row_text(y).find(utf8) != std::string::npos) return true;
  return false;
}

}  // namespace rainslide::tui
