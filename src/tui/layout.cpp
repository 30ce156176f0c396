// Pane layout: map left, status and legend right, chart and log along the bottom.
#include "tui/layout.hpp"

#include <algorithm>

namespace rainslide::tui {

Layout compute_layout(int width, int height) {
  Layout l;
  l.width = width;
  l.height = height;
  if (width < kMinWidth || height < kMinHeight) {
    l.too_small = true;
    return l;
  }
  constexpr int kStatusBox = 13;  // 11 status lines + border
  const int right = std::clamp(width / 3, 30, 40);
  const int bottom = height >= 26 ? 7 : 6;
  const int middle = height - 2 - bottom;
  l.header = {0, 0, width, 1};
  l.footer = {0, height - 1, width, 1};
  l.map = {0, 1, width - right, middle};
  const int status_h = std::min(kStatusBox, middle - 4);
  l.status = {width - right, 1, right, status_h};
  l.legend = {width - right, 1 + status_h, right, middle - status_h};
  const int chart_w = width * 11 / 20;
  l.chart = {0, 1 + middle, chart_w, bottom};
  l.log = {chart_w, 1 + middle, width - chart_w, bottom};
  return l;
}

}  // namespace rainslide::tui
