// Histograms with linear or logarithmic bins, and the empirical complementary CDF.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace rainslide::stats {

enum class BinScale { kLinear, kLogarithmic };

// Which histogram column a least-squares fit reads (see fit_exponential.hpp, fit_power_law.hpp).
enum class HistogramValue { kCount, kDensity };

// Bins i = 0 .. bins-1 are [edges[i], edges[i+1]); the last one is closed, [.., hi], only when
// include_upper_edge is set (the automatic ranges set it so the maximum is counted).
struct HistogramSpec {
  BinScale scale = BinScale::kLinear;
  double lo = 0.0;        // lower edge; > 0 for logarithmic bins
  double hi = 1.0;        // upper edge; > lo
  std::size_t bins = 10;  // >= 1
  bool include_upper_edge = false;
};

struct Histogram {
  BinScale scale = BinScale::kLinear;
  std::vector<double> edges;        // bins + 1, strictly increasing; geometric for log bins
  std::vector<std::size_t> counts;  // per bin
  std::vector<double> centres;  // arithmetic mid-point (linear) or geometric sqrt(e_i e_i+1) (log)
  std::vector<double> widths;   // e_i+1 - e_i
  std::vector<double> density;  // counts / (n_total * width): a pdf estimate; it integrates to
                                // the in-range fraction (n_total - underflow - overflow) / n_total
  std::size_t underflow = 0;    // values < lo (for log bins this includes every value <= 0)
  std::size_t overflow = 0;     // values >= hi (> hi when include_upper_edge)
  std::size_t n_total = 0;      // all values given, in range or not
  bool include_upper_edge = false;

  std::size_t bins() const { return counts.size(); }
  std::size_t in_range() const { return n_total - underflow - overflow; }
  std::vector<double> values(HistogramValue v) const;  // counts as doubles, or the density
};

// Bin `values` by `spec`. Throws std::invalid_argument on an empty sample, a non-finite value, or a
// bad spec (bins == 0, hi <= lo, lo <= 0 for log bins, non-finite edges).
Histogram make_histogram(std::span<const double> values, const HistogramSpec& spec);

Histogram linear_histogram(std::span<const double> values, double lo, double hi, std::size_t bins);
Histogram log_histogram(std::span<const double> values, double lo, double hi, std::size_t bins);

// Automatic range [min, max] of the data (for log bins: of the positive values; the others go to
// underflow), upper edge included. bins == 0 picks Sturges' ceil(log2 n) + 1. Throws
// std::invalid_argument when the range would be empty (all values equal, or no positive value for
// log bins): give an explicit range instead.
Histogram linear_histogram_auto(std::span<const double> values, std::size_t bins = 0);
Histogram log_histogram_auto(std::span<const double> values, std::size_t bins = 0);

// Sturges' rule ceil(log2 n) + 1, n >= 1.
std::size_t sturges_bin_count(std::size_t n);

// Empirical complementary CDF: x = the sorted unique values, p[k] = P(X >= x[k]) = (number of
// values >= x[k]) / n, so p[0] = 1 and p decreases strictly. Throws on empty or non-finite input.
struct Ccdf {
  std::vector<double> x;
  std::vector<double> p;
  std::size_t n = 0;
};
Ccdf empirical_ccdf(std::span<const double> values);

}  // namespace rainslide::stats
