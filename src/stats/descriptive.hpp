// Descriptive statistics over plain arrays: mean, variance, quantiles, Kolmogorov-Smirnov distance.
#pragma once

#include <cstddef>
#include <functional>
#include <span>

namespace rainslide::stats {

// All functions throw std::invalid_argument on an empty array or a non-finite element.

double mean(std::span<const double> values);
// Unbiased sample variance, divisor n - 1; needs n >= 2 (throws InsufficientData otherwise).
double variance(std::span<const double> values);
double standard_deviation(std::span<const double> values);

// Quantile with linear interpolation between order statistics (Hyndman & Fan type 7, the default
// of R and NumPy): position h = (n - 1) q in the sorted sample. q in [0, 1].
double quantile(std::span<const double> values, double q);
double median(std::span<const double> values);

// One-sample Kolmogorov-Smirnov distance D = sup_x |F_n(x) - F(x)| between the empirical CDF of
// `sorted` (ascending, as std::sort leaves it; checked) and a continuous model CDF. Ties are
// handled: the supremum is taken on both sides of every jump of F_n.
double ks_distance_sorted(std::span<const double> sorted, const std::function<double(double)>& cdf);
// Same, for an unsorted sample (sorts a copy).
double ks_distance(std::span<const double> values, const std::function<double(double)>& cdf);

}  // namespace rainslide::stats
