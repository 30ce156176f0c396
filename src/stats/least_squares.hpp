// Ordinary least-squares straight line y = intercept + slope x, with standard errors.
#pragma once

#include <cstddef>
#include <span>

namespace rainslide::stats {

struct LineFit {
  double intercept = 0.0;
  double slope = 0.0;
  double intercept_stderr = 0.0;  // from the residual variance SSR / (n - 2)
  double slope_stderr = 0.0;
  double r_squared = 0.0;  // 1 - SSR / SST; 1 when y is constant and fitted exactly
  std::size_t n = 0;       // points used
};

// Unweighted least squares via a QR decomposition of the (centred) design matrix. Needs n >= 3
// points (two would fit exactly and leave no residual degrees of freedom for the errors) and at
// least two distinct x; throws InsufficientData / std::invalid_argument otherwise.
LineFit fit_line(std::span<const double> x, std::span<const double> y);

}  // namespace rainslide::stats
