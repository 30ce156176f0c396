// Descriptive statistics over plain arrays.
#include "stats/descriptive.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "stats/insufficient_data.hpp"
#include "stats/validation.hpp"

namespace rainslide::stats {

double mean(std::span<const double> values) {
  detail::require_nonempty(values, "mean");
  detail::require_finite(values, "mean");
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double variance(std::span<const double> values) {
  detail::require_nonempty(values, "variance");
  if (values.size() < 2) throw InsufficientData("variance", values.size(), 2, "values");
  const double m = mean(values);
  // Two-pass with the compensating term: exact for constant data, accurate for large means.
  double ss = 0.0, comp = 0.0;
  for (double v : values) {
    ss += (v - m) * (v - m);
    comp += v - m;
  }
  const double n = static_cast<double>(values.size());
  return (ss - comp * comp / n) / (n - 1.0);
}

double standard_deviation(std::span<const double> values) { return std::sqrt(variance(values)); }

double quantile(std::span<const double> values, double q) {
  detail::require_nonempty(values, "quantile");
  detail::require_finite(values, "quantile");
  if (!(q >= 0.0 && q <= 1.0))
    throw std::invalid_argument("quantile: q = " + std::to_string(q) + " is outside [0, 1]");
  std::vector<double> s(values.begin(), values.end());
  std::sort(s.begin(), s.end());
  const double h = static_cast<double>(s.size() - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, s.size() - 1);
  return s[lo] + (h - static_cast<double>(lo)) * (s[hi] - s[lo]);
}

double median(std::span<const double> values) { return quantile(values, 0.5); }

double ks_distance_sorted(std::span<const double> sorted,
                          const std::function<double(double)>& cdf) {
  detail::require_nonempty(sorted, "ks_distance");
  detail::require_finite(sorted, "ks_distance");
  if (!std::is_sorted(sorted.begin(), sorted.end()))
    throw std::invalid_argument("ks_distance_sorted: sample is not sorted ascending");
  const double n = static_cast<double>(sorted.size());
  double d = 0.0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double f = cdf(sorted[i]);
    // Just below x_i the ECDF is at most i/n, at x_i at least (i+1)/n; with ties the extreme
    // indices of the tied run give the true jump ends, the ones in between cannot exceed them.
    d = std::max({d, (static_cast<double>(i) + 1.0) / n - f, f - static_cast<double>(i) / n});
  }
  return d;
}

double ks_distance(std::span<const double> values, const std::function<double(double)>& cdf) {
  detail::require_nonempty(values, "ks_distance");
  detail::require_finite(values, "ks_distance");
  std::vector<double> s(values.begin(), values.end());
  std::sort(s.begin(), s.end());
  return ks_distance_sorted(s, cdf);
}

}  // namespace rainslide::stats
