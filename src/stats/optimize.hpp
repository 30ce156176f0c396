// Derivative-free minimisation (Nelder-Mead) and a finite-difference Hessian for the MLE fits.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <functional>

namespace rainslide::stats {

using Objective = std::function<double(const Eigen::VectorXd&)>;

struct NelderMeadParams {
  double initial_step = 0.1;   // simplex edge added to each coordinate of the start point
  double f_tolerance = 1e-10;  // stop when max - min of f over the simplex is below this ...
  double x_tolerance = 1e-8;   // ... and the simplex is smaller than this in every coordinate
  std::size_t max_evaluations = 20000;
  std::size_t restarts = 2;  // restart from the best point: guards against a collapsed simplex
};

struct NelderMeadResult {
  Eigen::VectorXd x;
  double f = 0.0;
  std::size_t evaluations = 0;
  bool converged = false;  // tolerances met before max_evaluations
};

// Minimise f from x0 (standard coefficients: reflect 1, expand 2, contract 1/2, shrink 1/2).
// f may return +infinity (or NaN, treated as +infinity) to forbid a region, e.g. sigma <= 0.
NelderMeadResult nelder_mead(const Objective& f, const Eigen::VectorXd& x0,
                             const NelderMeadParams& params = {});

// Central-difference Hessian of f at x, step h_i = step * max(1, |x_i|).
Eigen::MatrixXd numeric_hessian(const Objective& f, const Eigen::VectorXd& x, double step = 1e-4);

}  // namespace rainslide::stats
