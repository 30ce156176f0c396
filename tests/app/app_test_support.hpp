// The app tests' shared pieces: a small slope's run options, and run folders compared file by
// file (what "byte-identical outputs" means there).
#pragma once

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include "app/runner.hpp"

namespace rainslide::testing {

// A scenario on an 8 x 8 slope that fails within a few time units (events come fast), every
// row written (quiet_stride 1).
inline app::RunOptions small_slope_options(const std::filesystem::path& scenario,
                                           const std::filesystem::path& out) {
  app::RunOptions o;
  o.scenario = scenario.string();
  o.out_dir = out;
  o.lua_dir = std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
  o.quiet_stride = 1;
  o.overrides = {{"grid_nx", "8"},        {"grid_ny", "8"},      {"slope_length", "20"},
                 {"slope_width", "8"},    {"rain_rate", "0.2"},  {"slope_angle", "34"},
                 {"friction_spread", "0.3"}, {"infiltration_lag", "0"}};
  return o;
}

// A fresh, empty folder under the temporary directory (its numbered siblings DIR.2 ... too).
inline std::filesystem::path fresh_dir(const std::string& prefix, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("rainslide_test_" + prefix + "_" + name);
  for (int n = 1; n <= 4; ++n) std::filesystem::remove_all(dir.string() + "." + std::to_string(n));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  REQUIRE(in);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// run.json without its one line that differs between identical runs (the wall time).
inline std::string run_json_without_wall_time(const std::filesystem::path& dir) {
  std::istringstream lines(read_file(dir / "run.json"));
  std::string out;
  for (std::string line; std::getline(lines, line);)
    if (line.find("\"wall_seconds\"") == std::string::npos) out += line + "\n";
  return out;
}

// The data files of two run folders, byte for byte.
inline void require_same_data(const std::filesystem::path& a, const std::filesystem::path& b,
                              std::initializer_list<const char*> files = {"timeseries.csv", "events.csv",
                                                                          "triggers.csv", "particles.csv"}) {
  for (const char* file : files) {
    INFO(file << ": " << a.string() << " vs " << b.string());
    REQUIRE(std::filesystem::exists(a / file));
    CHECK(read_file(a / file) == read_file(b / file));
  }
}

}  // namespace rainslide::testing
