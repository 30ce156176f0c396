// Student's t distribution and the t-interval for a mean (ensembles over seeds: docs/sweeps.md).
#pragma once

#include <cstddef>
#include <span>

namespace rainslide::stats {

// P(T <= t) for T ~ Student t with df > 0 degrees of freedom, through the regularized incomplete
// beta function I_x(df/2, 1/2), x = df / (df + t^2) (Abramowitz & Stegun 26.7.1, 26.5.27).
double student_t_cdf(double t, double df);
// The t with P(T <= t) = p, 0 < p < 1 (bisection on the CDF to 1e-12 relative).
double student_t_quantile(double p, double df);

// Mean of the finite values with the half-width of its two-sided `level` t-interval,
// t_{(1+level)/2, n-1} s / sqrt(n); half_width is NaN for n < 2 (no spread to go by).
struct MeanInterval {
  double mean = 0;
  double half_width = 0;
  std::size_t n = 0;  // finite values used
};
MeanInterval mean_interval(std::span<const double> values, double level = 0.95);

}  // namespace rainslide::stats
