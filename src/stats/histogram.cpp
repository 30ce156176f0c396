// Histogram binning (linear and logarithmic) and the empirical CCDF.
#include "stats/histogram.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "stats/validation.hpp"

namespace rainslide::stats {

namespace {

std::vector<double> bin_edges(const HistogramSpec& spec) {
  std::vector<double> edges(spec.bins + 1);
  const double n = static_cast<double>(spec.bins);
  if (spec.scale == BinScale::kLinear) {
    const double width = spec.hi - spec.lo;
    for (std::size_t i = 0; i <= spec.bins; ++i)
      edges[i] = spec.lo + width * (static_cast<double>(i) / n);
  } else {
    // Equal steps in log x: edges lo (hi/lo)^(i/bins).
    const double log_lo = std::log(spec.lo), log_span = std::log(spec.hi) - std::log(spec.lo);
    for (std::size_t i = 0; i <= spec.bins; ++i)
      edges[i] = std::exp(log_lo + log_span * (static_cast<double>(i) / n));
  }
  // The ends exactly as given, so range membership is decided against the caller's numbers.
  edges.front() = spec.lo;
  edges.back() = spec.hi;
  for (std::size_t i = 0; i < spec.bins; ++i)
    if (!(edges[i] < edges[i + 1]))
      throw std::invalid_argument("histogram: bin edges not strictly increasing (range [" +
                                  std::to_string(spec.lo) + ", " + std::to_string(spec.hi) +
                                  "] too narrow for " + std::to_string(spec.bins) + " bins)");
  return edges;
}

void check_spec(const HistogramSpec& spec) {
  if (spec.bins == 0) throw std::invalid_argument("histogram: bins must be >= 1");
  detail::require_finite(spec.lo, "histogram: lo");
  detail::require_finite(spec.hi, "histogram: hi");
  if (!(spec.hi > spec.lo))
    throw std::invalid_argument("histogram: hi = " + std::to_string(spec.hi) +
                                " must exceed lo = " + std::to_string(spec.lo));
  if (spec.scale == BinScale::kLogarithmic && !(spec.lo > 0.0))
    throw std::invalid_argument("histogram: logarithmic bins need lo > 0, got lo = " +
                                std::to_string(spec.lo));
}

}  // namespace

std::vector<double> Histogram::values(HistogramValue v) const {
  if (v == HistogramValue::kDensity) return density;
  return std::vector<double>(counts.begin(), counts.end());
}

Histogram make_histogram(std::span<const double> values, const HistogramSpec& spec) {
  detail::require_nonempty(values, "histogram");
  detail::require_finite(values, "histogram");
  check_spec(spec);

  Histogram h;
  h.scale = spec.scale;
  h.include_upper_edge = spec.include_upper_edge;
  h.edges = bin_edges(spec);
  h.counts.assign(spec.bins, 0);
  h.n_total = values.size();
  for (double v : values) {
    if (v < spec.lo) {
      ++h.underflow;
    } else if (v > spec.hi || (v == spec.hi && !spec.include_upper_edge)) {
      ++h.overflow;
    } else {
      // upper_bound against the stored edges, so the count agrees with the edges reported.
      auto it = std::upper_bound(h.edges.begin(), h.edges.end(), v);
      auto bin = static_cast<std::size_t>(it - h.edges.begin()) - 1;
      if (bin >= spec.bins) bin = spec.bins - 1;  // v == hi with the upper edge included
      ++h.counts[bin];
    }
  }
  h.centres.resize(spec.bins);
  h.widths.resize(spec.bins);
  h.density.resize(spec.bins);
  const double n = static_cast<double>(h.n_total);
  for (std::size_t i = 0; i < spec.bins; ++i) {
    const double a = h.edges[i], b = h.edges[i + 1];
    h.centres[i] = spec.scale == BinScale::kLinear ? 0.5 * (a + b) : std::sqrt(a * b);
    h.widths[i] = b - a;
    h.density[i] = static_cast<double>(h.counts[i]) / (n * h.widths[i]);
  }
  return h;
}

Histogram linear_histogram(std::span<const double> values, double lo, double hi, std::size_t bins) {
  return make_histogram(values, {BinScale::kLinear, lo, hi, bins, false});
}

Histogram log_histogram(std::span<const double> values, double lo, double hi, std::size_t bins) {
  return make_histogram(values, {BinScale::kLogarithmic, lo, hi, bins, false});
}

std::size_t sturges_bin_count(std::size_t n) {
  if (n == 0) throw std::invalid_argument("sturges_bin_count: n must be >= 1");
  return static_cast<std::size_t>(std::ceil(std::log2(static_cast<double>(n)))) + 1;
}

Histogram linear_histogram_auto(std::span<const double> values, std::size_t bins) {
  detail::require_nonempty(values, "linear_histogram_auto");
  detail::require_finite(values, "linear_histogram_auto");
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  if (!(*hi > *lo))
    throw std::invalid_argument("linear_histogram_auto: all " + std::to_string(values.size()) +
                                " values equal " + std::to_string(*lo) +
                                "; give an explicit range");
  if (bins == 0) bins = sturges_bin_count(values.size());
  return make_histogram(values, {BinScale::kLinear, *lo, *hi, bins, true});
}

Histogram log_histogram_auto(std::span<const double> values, std::size_t bins) {
  detail::require_nonempty(values, "log_histogram_auto");
  detail::require_finite(values, "log_histogram_auto");
  double lo = 0.0, hi = 0.0;
  std::size_t positive = 0;
  for (double v : values) {
    if (!(v > 0.0)) continue;
    lo = positive == 0 ? v : std::min(lo, v);
    hi = positive == 0 ? v : std::max(hi, v);
    ++positive;
  }
  if (positive == 0)
    throw std::invalid_argument("log_histogram_auto: no positive value among " +
                                std::to_string(values.size()));
  if (!(hi > lo))
    throw std::invalid_argument("log_histogram_auto: all positive values equal " +
                                std::to_string(lo) + "; give an explicit range");
  if (bins == 0) bins = sturges_bin_count(positive);
  return make_histogram(values, {BinScale::kLogarithmic, lo, hi, bins, true});
}

Ccdf empirical_ccdf(std::span<const double> values) {
  detail::require_nonempty(values, "empirical_ccdf");
  detail::require_finite(values, "empirical_ccdf");
  std::vector<double> s(values.begin(), values.end());
  std::sort(s.begin(), s.end());
  Ccdf c;
  c.n = s.size();
  const double n = static_cast<double>(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0 && s[i] == s[i - 1]) continue;
    c.x.push_back(s[i]);
    c.p.push_back(static_cast<double>(s.size() - i) / n);  // i values lie below s[i]
  }
  return c;
}

}  // namespace rainslide::stats
