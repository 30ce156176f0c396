// .dat writing at full precision and .gp preambles.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "export/dat_file.hpp"
#include "export/gnuplot_script.hpp"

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
