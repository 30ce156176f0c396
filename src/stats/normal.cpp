// Standard normal CDF, log-survival function and two-sided p-value.
#include "stats/normal.hpp"

#include <cmath>
#include <numbers>

namespace rainslide::stats {

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double normal_log_survival(double z) {
  // erfc keeps full relative precision down to ~1e-300 (z ~ 37); beyond, the asymptotic series
  // Q(z) ~ phi(z)/z (1 - 1/z^2 + 3/z^4 - 15/z^6), whose truncation error is < 1e-10 for z > 30.
  if (z < 30.0) return std::log(0.5 * std::erfc(z / std::numbers::sqrt2));
  const double z2 = z * z;
  const double series = 1.0 - 1.0 / z2 + 3.0 / (z2 * z2) - 15.0 / (z2 * z2 * z2);
  return -0.5 * z2 - std::log(z) - 0.5 * std::log(2.0 * std::numbers::pi) + std::log(series);
}

double normal_two_sided_p(double z) { return std::erfc(std::fabs(z) / std::numbers::sqrt2); }

}  // namespace rainslide::stats
