// Least-squares line and the optimiser helpers against hand-worked answers.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "stats/insufficient_data.hpp"
#include "stats/least_squares.hpp"
#include "stats/optimize.hpp"

namespace st = rainslide::stats;

TEST_CASE("a line through exact points is recovered with zero error", "[least_squares]") {
  const std::vector<double> x{0, 1, 2, 3}, y{2, 5, 8, 11};  // y = 2 + 3 x
  const st::LineFit f = st::fit_line(x, y);
  CHECK(f.intercept == Approx(2.0));
  CHECK(f.slope == Approx(3.0));
  CHECK(f.slope_stderr == Approx(0.0).margin(1e-12));
  CHECK(f.intercept_stderr == Approx(0.0).margin(1e-12));
  CHECK(f.r_squared == Approx(1.0));
  CHECK(f.n == 4);
}

TEST_CASE("least-squares errors on a hand-worked three-point example", "[least_squares]") {
  // x = {0,1,2}, y = {0,2,1}: Sxy = 1, Sxx = 2 -> slope 1/2, intercept 1/2; residuals
  // {-1/2, 1, -1/2}, SSR = 3/2, s^2 = 3/2; se(slope) = sqrt(3/4), se(intercept) =
  // sqrt(3/2 (1/3 + 1/2)) = sqrt(5/4); SST = 2 -> R^2 = 1/4.
  const std::vector<double> x{0, 1, 2}, y{0, 2, 1};
  const st::LineFit f = st::fit_line(x, y);
  CHECK(f.slope == Approx(0.5));
  CHECK(f.intercept == Approx(0.5));
  CHECK(f.slope_stderr == Approx(std::sqrt(0.75)));
  CHECK(f.intercept_stderr == Approx(std::sqrt(1.25)));
  CHECK(f.r_squared == Approx(0.25));
}

TEST_CASE("the least-squares line refuses what it cannot fit", "[least_squares]") {
  CHECK_THROWS_AS(st::fit_line(std::vector<double>{0, 1}, std::vector<double>{0, 1}),
                  st::InsufficientData);
  CHECK_THROWS_AS(st::fit_line(std::vector<double>{1, 1, 1}, std::vector<double>{0, 1, 2}),
                  std::invalid_argument);
  CHECK_THROWS_AS(st::fit_line(std::vector<double>{0, 1, 2}, std::vector<double>{0, 1}),
                  std::invalid_argument);
}

TEST_CASE("Nelder-Mead finds the Rosenbrock minimum at (1 - 1)", "[optimize]") {
  const st::Objective rosenbrock = [](const Eigen::VectorXd& v) {
    return 100.0 * std::pow(v(1) - v(0) * v(0), 2) + std::pow(1.0 - v(0), 2);
  };
  Eigen::VectorXd start(2);
  start << -1.2, 1.0;
  const st::NelderMeadResult r = st::nelder_mead(rosenbrock, start);
  CHECK(r.converged);
  CHECK(r.x(0) == Approx(1.0).margin(1e-5));
  CHECK(r.x(1) == Approx(1.0).margin(1e-5));
}

TEST_CASE("Nelder-Mead respects a forbidden region", "[optimize]") {
  // Minimum of (x - 2)^2 restricted to x <= 1 (infinity outside): at x = 1.
  const st::Objective f = [](const Eigen::VectorXd& v) {
    return v(0) > 1.0 ? std::numeric_limits<double>::infinity() : (v(0) - 2.0) * (v(0) - 2.0);
  };
  Eigen::VectorXd start(1);
  start << -3.0;
  CHECK(st::nelder_mead(f, start).x(0) == Approx(1.0).margin(1e-6));
}

TEST_CASE("numeric Hessian of a quadratic is exact", "[optimize]") {
  // f = x^2 + 3 x y + 5 y^2 -> H = [[2, 3], [3, 10]].
  const st::Objective f = [](const Eigen::VectorXd& v) {
    return v(0) * v(0) + 3.0 * v(0) * v(1) + 5.0 * v(1) * v(1);
  };
  Eigen::VectorXd at(2);
  at << 0.7, -1.3;
  const Eigen::MatrixXd h = st::numeric_hessian(f, at);
  CHECK(h(0, 0) == Approx(2.0).epsilon(1e-6));
  CHECK(h(0, 1) == Approx(3.0).epsilon(1e-6));
  CHECK(h(1, 0) == Approx(3.0).epsilon(1e-6));
  CHECK(h(1, 1) == Approx(10.0).epsilon(1e-6));
}
