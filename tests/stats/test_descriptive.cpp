// Descriptive statistics against hand-worked values.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "stats/descriptive.hpp"
#include "stats/insufficient_data.hpp"
#include "stats/normal.hpp"

namespace st = rainslide::stats;

TEST_CASE("mean - variance and quantiles of small samples", "[descriptive]") {
  const std::vector<double> x{4.0, 1.0, 3.0, 2.0};
  CHECK(st::mean(x) == Approx(2.5));
  // squared deviations 2.25 + 0.25 + 0.25 + 2.25 = 5, over n - 1 = 3
  CHECK(st::variance(x) == Approx(5.0 / 3.0));
  CHECK(st::standard_deviation(x) == Approx(std::sqrt(5.0 / 3.0)));
  // type 7: h = 3 * 0.25 = 0.75 -> 1 + 0.75 (2 - 1)
  CHECK(st::quantile(x, 0.25) == Approx(1.75));
  CHECK(st::quantile(x, 0.0) == 1.0);
  CHECK(st::quantile(x, 1.0) == 4.0);
  CHECK(st::median(x) == Approx(2.5));
  CHECK(st::median(std::vector<double>{3.0, 1.0, 2.0}) == 2.0);
  // constant data: exactly zero variance
  CHECK(st::variance(std::vector<double>{1e9 + 0.1, 1e9 + 0.1, 1e9 + 0.1}) == 0.0);
}

TEST_CASE("descriptive statistics refuse bad input", "[descriptive]") {
  const std::vector<double> empty;
  CHECK_THROWS_AS(st::mean(empty), std::invalid_argument);
  CHECK_THROWS_AS(st::mean(std::vector<double>{1.0, std::nan("")}), std::invalid_argument);
  CHECK_THROWS_AS(st::variance(std::vector<double>{1.0}), st::InsufficientData);
  CHECK_THROWS_AS(st::quantile(std::vector<double>{1.0}, 1.5), std::invalid_argument);
  CHECK_THROWS_AS(st::ks_distance_sorted(std::vector<double>{2.0, 1.0}, [](double u) { return u; }),
                  std::invalid_argument);
}

TEST_CASE("KS distance against a uniform CDF - with and without ties", "[descriptive]") {
  const auto uniform = [](double u) { return std::clamp(u, 0.0, 1.0); };
  // {0.25, 0.5, 0.75}: the largest gaps are 0.25 at both ends (hand-worked).
  CHECK(st::ks_distance(std::vector<double>{0.75, 0.25, 0.5}, uniform) == Approx(0.25));
  // Two tied values at 0.5: the ECDF jumps from 0 to 1 where F = 0.5.
  CHECK(st::ks_distance(std::vector<double>{0.5, 0.5}, uniform) == Approx(0.5));
  // A single value at 0.9: max(1 - 0.9, 0.9 - 0).
  CHECK(st::ks_distance(std::vector<double>{0.9}, uniform) == Approx(0.9));
}

TEST_CASE("standard normal functions match tabulated values", "[normal]") {
  CHECK(st::normal_cdf(0.0) == 0.5);
  CHECK(st::normal_cdf(1.959963984540054) == Approx(0.975).epsilon(1e-12));
  CHECK(st::normal_two_sided_p(1.959963984540054) == Approx(0.05).epsilon(1e-10));
  CHECK(st::normal_two_sided_p(-1.959963984540054) == Approx(0.05).epsilon(1e-10));
  // Q(10) = 7.6198530241605e-24 (standard tables).
  CHECK(st::normal_log_survival(10.0) == Approx(std::log(7.6198530241605e-24)).epsilon(1e-12));
  // The asymptotic branch (z >= 30) joins the erfc branch smoothly.
  const double below = st::normal_log_survival(std::nextafter(30.0, 0.0));
  const double above = st::normal_log_survival(30.0);
  CHECK(above == Approx(below).epsilon(1e-12));
  // Far tail: finite and dominated by -z^2 / 2.
  const double far = st::normal_log_survival(100.0);
  CHECK(std::isfinite(far));
  CHECK(far ==
        Approx(-5000.0 - std::log(100.0) - 0.5 * std::log(2.0 * std::numbers::pi)).epsilon(1e-6));
}
