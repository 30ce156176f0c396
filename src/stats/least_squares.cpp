// Ordinary least-squares straight line, solved with Eigen's Householder QR.
#include "stats/least_squares.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

#include "stats/insufficient_data.hpp"
#include "stats/validation.hpp"

namespace rainslide::stats {

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size())
    throw std::invalid_argument("fit_line: x has " + std::to_string(x.size()) + " points, y has " +
                                std::to_string(y.size()));
  detail::require_finite(x, "fit_line x");
  detail::require_finite(y, "fit_line y");
  const std::size_t n = x.size();
  if (n < 3) throw InsufficientData("least-squares line", n, 3, "points");

  const Eigen::Map<const Eigen::VectorXd> xv(x.data(), static_cast<Eigen::Index>(n));
  const Eigen::Map<const Eigen::VectorXd> yv(y.data(), static_cast<Eigen::Index>(n));
  // Centring x makes the two columns orthogonal: better conditioned, and the intercept error
  // follows from the slope error without a cross term.
  const double x_mean = xv.mean();
  Eigen::MatrixXd design(static_cast<Eigen::Index>(n), 2);
  design.col(0).setOnes();
  design.col(1) = xv.array() - x_mean;
  const double sxx = design.col(1).squaredNorm();
  if (!(sxx > 0.0))
    throw std::invalid_argument("fit_line: all x are equal, the slope is undefined");

  const Eigen::Vector2d beta = design.colPivHouseholderQr().solve(yv);
  const Eigen::VectorXd residual = yv - design * beta;
  const double ssr = residual.squaredNorm();
  const double sst = (yv.array() - yv.mean()).matrix().squaredNorm();
  const double s2 = ssr / static_cast<double>(n - 2);

  LineFit fit;
  fit.n = n;
  fit.slope = beta(1);
  fit.intercept = beta(0) - beta(1) * x_mean;
  fit.slope_stderr = std::sqrt(s2 / sxx);
  fit.intercept_stderr = std::sqrt(s2 * (1.0 / static_cast<double>(n) + x_mean * x_mean / sxx));
  fit.r_squared = sst > 0.0 ? 1.0 - ssr / sst : 1.0;
  return fit;
}

}  // namespace rainslide::stats
