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
  // The strip chart's rows (panels.hpp, chart_rows): all of them from 40 rows on.
  const int bottom = height >= 40 ? 10 : (height >= 26 ? 7 : 6);
  const int middle = height - 2 - bottom;
  const bool tall = width >= kTallColumnWidth;
  const int right = tall ? std::clamp(width * 7 / 20, 30, 44) : std::clamp(width / 3, 30, 40);
  const int column = tall ? height - 2 : middle;  // rows of the right column
  l.header = {0, 0, width, 1};
  l.footer = {0, height - 1, width, 1};
  l.map = {0, 1, width - right, middle};
  // The legend gets half the column, up to what the factor-of-safety views list, and whatever
  // the status does not need; the status drops its least important lines to fit.
  const int legend_h = std::max(column - kStatusBox, std::min(13, column / 2));
  const int status_h = column - legend_h;
  l.status = {width - right, 1, right, status_h};
  l.legend = {width - right, 1 + status_h, right, legend_h};
  const int band = tall ? width - right : width;  // the chart and log share this width
  const int chart_w = band * 11 / 20;
  l.chart = {0, 1 + middle, chart_w, bottom};
  l.log = {chart_w, 1 + middle, band - chart_w, bottom};
  return l;
}

}  // namespace rainslide::tui
