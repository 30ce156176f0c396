// .dat writing at full precision and .gp preambles.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include <cstdio>
#include <sstream>
#include <string>

#include "export/dat_file.hpp"
#include "export/gnuplot_script.hpp"
#include "export/number_format.hpp"

using namespace rainslide::exporter;

TEST_CASE("numbers are written so that they read back exactly", "[export][dat]") {
  for (const double v : {0.1, 1.0 / 3.0, 1e-300, -2.5e17, 5.74e-4, 3.141592653589793, 0.0}) {
    const std::string s = format_number(v);
    CHECK(std::strtod(s.c_str(), nullptr) == v);
  }
  CHECK(format_number(1.0 / 3.0).size() >= 17);  // more than file1d's 6 digits
  CHECK(format_number(NAN) == "NaN");
  CHECK(format_number(INFINITY) == "Inf");
  CHECK(format_number(-INFINITY) == "-Inf");
}

namespace {

// The fewest significant digits printf needs for `v` to read back exactly: the independent
// oracle of "shortest round-trip".
int shortest_digits(double v) {
  for (int p = 1; p <= 17; ++p) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", p, v);
    if (std::strtod(buffer, nullptr) == v) return p;
  }
  return 17;
}

int significant_digits(const std::string& s) {
  std::string mantissa = s.substr(0, s.find_first_of("eE"));
  std::string digits;
  for (const char c : mantissa)
    if (c >= '0' && c <= '9') digits += c;
  const auto first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 1;
  digits = digits.substr(first);
  // Trailing zeros of a whole number ("1500") are not significant digits of the shortest form.
  if (mantissa.find('.') == std::string::npos) digits.erase(digits.find_last_not_of('0') + 1);
  return static_cast<int>(digits.size());
}

}  // namespace

TEST_CASE("CSV numbers are the shortest text that reads back to the same double",
          "[export][csv]") {
  const auto put = [](double v) {
    std::ostringstream out;
    rainslide::exporter::put_number(out, v);
    return out.str();
  };
  CHECK(put(1.13) == "1.13");
  CHECK(put(0.01) == "0.01");
  CHECK(put(981) == "981");
  // 113 steps of dt = 0.01 are not the double nearest 1.13: the exact clock needs 17 digits.
  CHECK(113 * 0.01 != 1.13);
  CHECK(put(113 * 0.01) == "1.1300000000000001");
  for (const double v : {1.13, 113 * 0.01, 0.1 + 0.2, 1.0 / 3.0, 1e-300, -2.5e17, 5.74e-4,
                         3.141592653589793, 1064.14, 1500.0, 0.009999999999990905}) {
    INFO(v);
    const std::string s = put(v);
    CHECK(std::strtod(s.c_str(), nullptr) == v);         // bit-exact back
    CHECK(significant_digits(s) == shortest_digits(v));  // and no longer than needed
    CHECK(format_number(v) == s);                        // .dat and CSV agree
  }
}

TEST_CASE("a DatFile has '#' headers - whitespace columns and two blank lines between blocks",
          "[export][dat]") {
  DatFile d;
  d.header("scenario: s\nseed: 3");
  d.add_block({"first", {{"x", {1, 2}}, {"y", {0.5, 0.25}}}});
  d.add_block({"second", {{"x", {3}}, {"y", {4}}}});
  const std::string s = d.str();
  CHECK(s.rfind("# scenario: s\n# seed: 3\n# index 0: first (2 rows)\n# 1:x 2:y\n1 0.5\n2 0.25\n", 0) == 0);
  CHECK(s.find("2 0.25\n\n\n# index 1: second (1 rows)\n# 1:x 2:y\n3 4\n") != std::string::npos);
  CHECK_THROWS_AS(d.add_block({"empty", {{"x", {}}}}), std::invalid_argument);
  CHECK_THROWS_AS(d.add_block({"ragged", {{"x", {1, 2}}, {"y", {1}}}}), std::invalid_argument);
  CHECK_THROWS_AS(d.add_block({"none", {}}), std::invalid_argument);
}

TEST_CASE("gnuplot literals", "[export][gp]") {
  CHECK(gp_quote("it's a\\b") == "'it''s a\\b'");
  CHECK(gp_number(2.0) == "2.0");     // not integer arithmetic in gnuplot
  CHECK(gp_number(0.5) == "0.5");
  CHECK(gp_number(INFINITY) == "(1.0/0)");
}

TEST_CASE("a script starts with the term switch and sets the output by term", "[export][gp]") {
  GnuplotScript gp("energy", "test", {640, 400, 12});
  gp.line("plot 'energy.dat' using 1:2");
  const std::string s = gp.str();
  const auto first_command = s.find("if (");
  REQUIRE(first_command != std::string::npos);
  const std::string expected = "if (!exists(\"term\")) term = \"pngcairo\"\n";
  CHECK(s.compare(first_command, expected.size(), expected) == 0);
  // Every line before it is a comment.
  std::size_t pos = 0;
  while (pos < first_command) {
    CHECK(s[pos] == '#');
    pos = s.find('\n', pos) + 1;
  }
  CHECK(s.find("size 640,400 font \",12\"") != std::string::npos);
  CHECK(s.find("set output outbase.\".png\"") != std::string::npos);
  CHECK(s.find("set output outbase.\".svg\"") != std::string::npos);
  CHECK(s.find("plot 'energy.dat' using 1:2\n") != std::string::npos);
}
