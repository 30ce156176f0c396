// Histogram binning and the empirical CCDF against hand-worked small cases.
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "sampling_helpers.hpp"
#include "stats/histogram.hpp"

namespace st = rainslide::stats;
using Counts = std::vector<std::size_t>;

TEST_CASE("linear bins: {0.5 1.5 1.6 2.5} on (0 3) in 3 bins", "[histogram]") {
  const std::vector<double> x{0.5, 1.5, 1.6, 2.5};
  const st::Histogram h = st::linear_histogram(x, 0.0, 3.0, 3);
  CHECK(h.edges == std::vector<double>{0.0, 1.0, 2.0, 3.0});
  CHECK(h.counts == Counts{1, 2, 1});
  CHECK(h.centres == std::vector<double>{0.5, 1.5, 2.5});
  CHECK(h.widths == std::vector<double>{1.0, 1.0, 1.0});
  // density = count / (n width) = {1, 2, 1} / 4
  CHECK(h.density == std::vector<double>{0.25, 0.5, 0.25});
  CHECK(h.underflow == 0);
  CHECK(h.overflow == 0);
  CHECK(h.n_total == 4);
}

TEST_CASE("values outside the range are counted - edges are half-open", "[histogram]") {
  // -1 < 0: underflow. 0 -> bin 0, 1.0 (an edge) -> bin 1, 2.999 -> bin 2.
  // 3 (the upper edge, not included) and 4: overflow.
  const std::vector<double> x{-1.0, 0.0, 1.0, 2.999, 3.0, 4.0};
  const st::Histogram h = st::linear_histogram(x, 0.0, 3.0, 3);
  CHECK(h.counts == Counts{1, 1, 1});
  CHECK(h.underflow == 1);
  CHECK(h.overflow == 2);
  CHECK(h.in_range() == 3);
  // density still divides by all 6 values: 1 / (6 * 1)
  CHECK(h.density[0] == Approx(1.0 / 6.0));

  st::HistogramSpec closed{st::BinScale::kLinear, 0.0, 3.0, 3, true};
  const st::Histogram hc = st::make_histogram(x, closed);
  CHECK(hc.counts == Counts{1, 1, 2});  // 3.0 now belongs to the last bin
  CHECK(hc.overflow == 1);
}

TEST_CASE("logarithmic bins have geometric edges and centres", "[histogram]") {
  // [1, 1000] in 3 bins: edges 1, 10, 100, 1000; geometric centres sqrt(10), sqrt(1000), sqrt(1e5).
  // 0 and 0.5 underflow; 2, 5 -> bin 0; 20, 50 -> bin 1; 999 -> bin 2; 1000 overflows.
  const std::vector<double> x{2.0, 5.0, 20.0, 50.0, 999.0, 0.0, 0.5, 1000.0};
  const st::Histogram h = st::log_histogram(x, 1.0, 1000.0, 3);
  REQUIRE(h.edges.size() == 4);
  CHECK(h.edges[0] == 1.0);
  CHECK(h.edges[1] == Approx(10.0));
  CHECK(h.edges[2] == Approx(100.0));
  CHECK(h.edges[3] == 1000.0);
  CHECK(h.centres[0] == Approx(std::sqrt(10.0)));
  CHECK(h.centres[1] == Approx(std::sqrt(1000.0)));
  CHECK(h.centres[2] == Approx(std::sqrt(100000.0)));
  CHECK(h.counts == Counts{2, 2, 1});
  CHECK(h.underflow == 2);
  CHECK(h.overflow == 1);
  // ratio of consecutive edges constant
  CHECK(h.edges[2] / h.edges[1] == Approx(h.edges[1] / h.edges[0]));
  // density of bin 0: 2 / (8 * 9)
  CHECK(h.density[0] == Approx(2.0 / 72.0));
  CHECK(h.density[1] == Approx(2.0 / 720.0));
}

TEST_CASE("automatic ranges cover the data and include the maximum", "[histogram]") {
  // {1..5}, 2 bins: range [1, 5], edges {1, 3, 5}; [1,3) holds 1, 2; [3,5] holds 3, 4, 5.
  const st::Histogram h = st::linear_histogram_auto(std::vector<double>{1, 2, 3, 4, 5}, 2);
  CHECK(h.edges == std::vector<double>{1.0, 3.0, 5.0});
  CHECK(h.counts == Counts{2, 3});
  CHECK(h.overflow == 0);
  CHECK(h.include_upper_edge);

  // Log: positive range [1, 100], edges {1, 10, 100}; the zero is underflow.
  const st::Histogram g = st::log_histogram_auto(std::vector<double>{0, 1, 3, 30, 100}, 2);
  CHECK(g.edges[0] == 1.0);
  CHECK(g.edges[1] == Approx(10.0));
  CHECK(g.edges[2] == 100.0);
  CHECK(g.counts == Counts{2, 2});
  CHECK(g.underflow == 1);

  // bins = 0: Sturges, ceil(log2 5) + 1 = 4.
  CHECK(st::linear_histogram_auto(std::vector<double>{1, 2, 3, 4, 5}).bins() == 4);
}

TEST_CASE("Sturges' rule", "[histogram]") {
  CHECK(st::sturges_bin_count(1) == 1);      // ceil(0) + 1
  CHECK(st::sturges_bin_count(8) == 4);      // 3 + 1
  CHECK(st::sturges_bin_count(9) == 5);      // ceil(3.17) + 1
  CHECK(st::sturges_bin_count(1000) == 11);  // ceil(9.97) + 1
}

TEST_CASE("every value is accounted for", "[histogram]") {
  const auto x = rainslide::stats::testing::uniform_sample(5000, -2.0, 12.0, 3);
  for (const auto scale : {st::BinScale::kLinear, st::BinScale::kLogarithmic}) {
    const st::Histogram h = st::make_histogram(x, {scale, 0.5, 10.0, 17, false});
    const std::size_t in = std::accumulate(h.counts.begin(), h.counts.end(), std::size_t{0});
    CHECK(in + h.underflow + h.overflow == x.size());
    CHECK(in == h.in_range());
    // the density integrates to the in-range fraction
    double mass = 0.0;
    for (std::size_t i = 0; i < h.bins(); ++i) mass += h.density[i] * h.widths[i];
    CHECK(mass == Approx(static_cast<double>(in) / static_cast<double>(x.size())));
  }
}

TEST_CASE("histograms refuse bad input", "[histogram]") {
  const std::vector<double> x{1.0, 2.0};
  CHECK_THROWS_AS(st::linear_histogram(std::vector<double>{}, 0, 1, 2), std::invalid_argument);
  CHECK_THROWS_AS(st::linear_histogram(std::vector<double>{1.0, std::nan("")}, 0, 1, 2),
                  std::invalid_argument);
  CHECK_THROWS_AS(st::linear_histogram(x, 0, 1, 0), std::invalid_argument);
  CHECK_THROWS_AS(st::linear_histogram(x, 1, 1, 2), std::invalid_argument);
  CHECK_THROWS_AS(st::log_histogram(x, 0.0, 10, 2), std::invalid_argument);
  CHECK_THROWS_AS(st::linear_histogram_auto(std::vector<double>{3.0, 3.0}), std::invalid_argument);
  CHECK_THROWS_AS(st::log_histogram_auto(std::vector<double>{0.0, -1.0}), std::invalid_argument);
}

TEST_CASE("empirical CCDF of a small sample with a tie", "[histogram][ccdf]") {
  // {3, 1, 2, 2}: P(X >= 1) = 4/4, P(X >= 2) = 3/4, P(X >= 3) = 1/4.
  const st::Ccdf c = st::empirical_ccdf(std::vector<double>{3.0, 1.0, 2.0, 2.0});
  CHECK(c.x == std::vector<double>{1.0, 2.0, 3.0});
  CHECK(c.p == std::vector<double>{1.0, 0.75, 0.25});
  CHECK(c.n == 4);
  CHECK_THROWS_AS(st::empirical_ccdf(std::vector<double>{}), std::invalid_argument);
}
