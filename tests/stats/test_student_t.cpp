// Student's t against the published table (Abramowitz & Stegun, Table 26.10) and closed forms.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "stats/student_t.hpp"

using namespace rainslide::stats;

TEST_CASE("the t CDF matches its closed forms for 1 and 2 degrees of freedom") {
  const double pi = std::acos(-1.0);
  for (const double t : {-7.0, -1.5, -0.2, 0.0, 0.3, 1.0, 2.5, 40.0}) {
    CHECK(student_t_cdf(t, 1) == Approx(0.5 + std::atan(t) / pi).epsilon(1e-12));  // Cauchy
    CHECK(student_t_cdf(t, 2) == Approx(0.5 + t / (2 * std::sqrt(2 + t * t))).epsilon(1e-12));
  }
}

TEST_CASE("two-sided 95 % t quantiles are the table's") {
  // t_{0.975, df}, A & S Table 26.10.
  const std::vector<std::pair<double, double>> table{
      {1, 12.706}, {2, 4.303}, {3, 3.182}, {5, 2.571}, {10, 2.228}, {19, 2.093}, {30, 2.042}, {120, 1.980}};
  for (const auto& [df, t] : table) CHECK(student_t_quantile(0.975, df) == Approx(t).margin(0.0005));
  CHECK(student_t_quantile(0.025, 10) == Approx(-2.228).margin(0.0005));
  CHECK(student_t_quantile(0.995, 4) == Approx(4.604).margin(0.0005));
}

TEST_CASE("the mean's t-interval: mean +- t s / sqrt(n) over the finite values") {
  const std::vector<double> v{1, 2, 3, 4, 5, std::nan("")};
  const MeanInterval m = mean_interval(v);
  CHECK(m.n == 5);
  CHECK(m.mean == Approx(3));
  // s = sqrt(2.5), t_{0.975, 4} = 2.776 (the table's).
  CHECK(m.half_width == Approx(2.776 * std::sqrt(2.5) / std::sqrt(5.0)).margin(0.001));
  CHECK(std::isnan(mean_interval(std::vector<double>{7}).half_width));
  CHECK(mean_interval(std::vector<double>{7}).mean == 7);
  CHECK(mean_interval(std::vector<double>{}).n == 0);
}
