// Hand-made run folders for the export tests: files exactly as the runner writes them, with
// values chosen so that the expected counts and fit inputs are known without running our code.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "export/run_schema.hpp"

namespace rainslide::test {

namespace fs = std::filesystem;

// A fresh empty folder under the build tree, unique per test and process.
inline fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::path(RAINSLIDE_BINARY_DIR) / "test-export-scratch" /
                       name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

inline std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// The shape of a fixture run.
struct FixtureSpec {
  std::string scenario = "fixture";
  int seed = 7;
  int quiet_rows = 20;         // timeseries rows with KE = 0
  int moving_rows = 200;       // rows with KE > 0: exponential quantiles, mean 1/lambda
  double lambda = 2000.0;      // [1/energy]
  int triggers = 121;          // triggers.csv rows (one interval per consecutive pair)
  int simultaneous = 20;       // of the intervals, this many are exactly 0
  double alpha = 2.5;          // Pareto exponent of the positive intervals
  double interval_min = 0.5;   // their x_min
  int grid_nx = 5, grid_ny = 4;
  bool trigger_vs_slope = false;
  std::string units;    // params.units in run.json ("cgs", "model"); empty: not written
  std::string reading;  // run.json "reading"; empty: not written
  // The water model's timeseries columns (runoff ... below_one) and particles.csv's saturation
  // and pore_pressure_ratio; without them the folder looks like one from before the water model.
  bool water_columns = false;
  bool no_capacity = false;    // with water_columns: hydrology "unbounded", saturation and r_u 0
  int rain_stops_at_row = -1;  // rows from this one on have rain_intensity 0 (>= 0)
  int schema = 0;              // run.json "schema"; 0: not written (a folder of version 1)
};

// Counts the tests can check against.
struct FixtureCounts {
  int timeseries_rows = 0;
  int positive_ke = 0;
  int triggers = 0;
  int zero_intervals = 0;
  int positive_intervals = 0;
  int events = 0;
  int particles = 0, resting = 0, moving = 0, left = 0;
  std::vector<double> ke_samples;
  // Per timeseries row, as written (the water columns only with spec.water_columns).
  std::vector<double> rain_time, dynamics_time, rain_intensity, saturation, mean_ru, max_ru, min_fs,
      mean_fs, total_water, runoff;
  std::vector<int> moving_per_row, below_one;
  // Per particle, with spec.water_columns.
  std::vector<double> particle_saturation, particle_ru;
};

inline FixtureCounts write_run_folder(const fs::path& dir, const FixtureSpec& spec = {}) {
  FixtureCounts c;
  fs::create_directories(dir);
  std::ostringstream json;
  json << "{";
  if (spec.schema != 0) json << "\"schema\": " << spec.schema << ", ";
  json << "\"scenario\": \"" << spec.scenario << "\", \"seed\": " << spec.seed
       << ", \"version\": \"0.1.0-test\", \"until\": 300, ";
  if (!spec.reading.empty()) json << "\"reading\": \"" << spec.reading << "\", ";
  json << "\"status\": \"completed\", "
          "\"wall_seconds\": 1.5, \"steps\": 30000, \"params\": {\"slope_angle\": 45, "
          "\"static_friction_dry\": 1.15, \"static_friction_wet\": 0.7, "
          "\"dynamic_friction_dry\": 0.65, \"dynamic_friction_wet\": 0.34, \"cohesion\": 0.01, "
          "\"slope_length\": 10, \"slope_width\": 5, \"toe\": -1, ";
  if (!spec.units.empty()) json << "\"units\": \"" << spec.units << "\", ";
  if (spec.water_columns)
    json << "\"hydrology\": \"" << (spec.no_capacity ? "unbounded" : "reservoir")
         << "\", \"saturated_pore_pressure_ratio\": 0.5, ";
  json << "\"time_scale_separation\": true, \"rain_mode\": \"multiplicative\"}}\n";
  write_text(dir / "run.json", json.str());

  std::ostringstream ts;
  namespace schema = exporter::schema;
  // The older layout is the columns before the water model's.
  ts << schema::header(schema::timeseries::kColumns,
                       spec.water_columns ? schema::timeseries::kColumns.size()
                                          : schema::timeseries::kRequired);
  int step = 0;
  double rain = 0, dyn = 0;
  const auto row = [&](double ke, int moving) {
    ++step;
    dyn += 0.01;
    if (moving == 0) rain += 0.01;
    const double mus = 0.7 + 0.45 * std::exp(-0.01 * rain);
    const double mud = 0.34 + 0.31 * std::exp(-0.01 * rain);
    const int intensity =
        spec.rain_stops_at_row >= 0 && c.timeseries_rows >= spec.rain_stops_at_row ? 0 : 1;
    ts << step << "," << num(rain) << "," << num(dyn) << "," << num(ke) << "," << moving << ","
       << step / 3 << ",0,20," << num(moving > 0 ? 0.01 * moving : 0.0) << "," << num(1e-6 * step)
       << "," << num(mus) << "," << num(mud) << "," << intensity << "," << step / 50;
    c.rain_time.push_back(rain);
    c.dynamics_time.push_back(dyn);
    c.rain_intensity.push_back(intensity);
    c.moving_per_row.push_back(moving);
    c.total_water.push_back(1e-6 * step);
    if (spec.water_columns) {
      // Saturation rising toward 1, r_u behind it, the factor of safety falling through 1 near
      // step 125 (and staying positive over the 220 steps); below_one counts from there.
      const double sat = spec.no_capacity ? 0.0 : step / (step + 50.0);
      const double ru = 0.4 * sat, ru_max = 0.5 * sat;
      const double fs_min = 2.0 - 0.008 * step, fs_mean = 3.0 - 0.008 * step;
      const int below = step > 125 ? (step - 125) / 10 : 0;
      const double runoff = spec.no_capacity ? 0.0 : 1e-7 * step;
      ts << "," << num(runoff) << "," << num(sat) << "," << num(ru) << "," << num(ru_max) << ","
         << num(fs_min) << "," << num(fs_mean) << "," << below;
      c.runoff.push_back(runoff);
      c.saturation.push_back(sat);
      c.mean_ru.push_back(ru);
      c.max_ru.push_back(ru_max);
      c.min_fs.push_back(fs_min);
      c.mean_fs.push_back(fs_mean);
      c.below_one.push_back(below);
    }
    ts << "\n";
    ++c.timeseries_rows;
  };
  // Ten bursts of motion (the rain clock stands still during each) between quiet stretches.
  const int bursts = 10;
  int quiet_left = spec.quiet_rows;
  for (int k = 0; k < spec.moving_rows; ++k) {
    if (k % std::max(1, spec.moving_rows / bursts) == 0 && quiet_left > 0) {
      const int q = std::max(1, spec.quiet_rows / (bursts + 1));
      for (int j = 0; j < q && quiet_left > 0; ++j, --quiet_left) row(0.0, 0);
    }
    // Exponential quantiles: an ideal sample of rate lambda.
    const double u = (k + 0.5) / spec.moving_rows;
    const double ke = -std::log(1.0 - u) / spec.lambda;
    row(ke, 1 + k % 5);
    c.ke_samples.push_back(ke);
    ++c.positive_ke;
  }
  for (; quiet_left > 0; --quiet_left) row(0.0, 0);
  write_text(dir / "timeseries.csv", ts.str());

  std::ostringstream tr;
  tr << schema::header(schema::triggers::kColumns);
  double t = 1.0;
  const int intervals = spec.triggers - 1;
  int positive = 0;
  for (int k = 0; k < spec.triggers; ++k) {
    if (k > 0) {
      if (k <= spec.simultaneous) {
        ++c.zero_intervals;  // same rain time as the previous trigger
      } else {
        const int j = positive++;
        const double u = (j + 0.5) / (intervals - spec.simultaneous);
        t += spec.interval_min * std::pow(1.0 - u, -1.0 / (spec.alpha - 1.0));
      }
    }
    tr << num(t) << "," << num(t + 0.5 * k) << "," << k % 20 << "," << k / 3 << ",1.5,2.5\n";
    ++c.triggers;
  }
  c.positive_intervals = positive;
  write_text(dir / "triggers.csv", tr.str());

  std::ostringstream ev;
  ev << schema::header(schema::events::kColumns);
  // Sizes 1..40 with N(>= s) falling roughly as s^-1: size s appears floor(40/s) - floor(40/(s+1)) times.
  int id = 0;
  for (int s = 1; s <= 40; ++s) {
    const int times = 40 / s - 40 / (s + 1);
    for (int r = 0; r < times; ++r) {
      ev << id << "," << num(10.0 * id) << "," << num(10.0 * id) << "," << num(10.0 * id + 1)
         << ",1," << s << ",0," << num(1e-4 * s) << "," << num(1e-5 * s) << ",3,1,2\n";
      ++id;
    }
  }
  c.events = id;
  write_text(dir / "events.csv", ev.str());

  std::ostringstream pa;
  pa << schema::header(schema::particles::kColumns, spec.water_columns
                                                        ? schema::particles::kColumns.size()
                                                        : schema::particles::kRequired);
  int pid = 0;
  for (int i = 0; i < spec.grid_nx; ++i)
    for (int j = 0; j < spec.grid_ny; ++j) {
      const char* status = pid % 5 == 0 ? "left" : (pid % 3 == 0 ? "moving" : "resting");
      const double dx = pid % 5 == 0 ? 10.2 - i : (pid % 3 == 0 ? 0.7 : 0.1);
      pa << pid << "," << i + 0.5 << "," << j + 0.5 << "," << num(i + 0.5 + dx) << ","
         << num(j + 0.5) << ",0,0,0.0001," << num(1e-6 * pid) << "," << status;
      if (spec.water_columns) {
        const double sat = 0.01 * pid, ru = 0.005 * pid;
        pa << "," << num(sat) << "," << num(ru);
        c.particle_saturation.push_back(sat);
        c.particle_ru.push_back(ru);
      }
      pa << "\n";
      if (pid % 5 == 0) ++c.left;
      else if (pid % 3 == 0) ++c.moving;
      else ++c.resting;
      ++pid;
    }
  c.particles = pid;
  write_text(dir / "particles.csv", pa.str());

  if (spec.trigger_vs_slope) {
    write_text(dir / "trigger_vs_slope.csv",
               "slope_angle,trigger_time,predicted\n"
               "50,12.5,12\n40,30,29.5\n45,20.25,20\n35,nan,nan\n55,7,6.5\n");
  }
  return c;
}

// A .dat file read back: header lines (without "# ") and the numeric blocks.
struct ParsedDat {
  std::vector<std::string> header;           // lines before the first data line
  std::vector<std::vector<std::vector<double>>> blocks;  // block -> row -> column
  bool all_numeric = true;
  std::string first_bad;
};

inline ParsedDat parse_dat(const fs::path& file) {
  ParsedDat d;
  std::ifstream in(file);
  std::string line;
  int blank_run = 0;
  bool in_data = false;
  d.blocks.emplace_back();
  while (std::getline(in, line)) {
    if (line.empty()) {
      ++blank_run;
      continue;
    }
    if (blank_run >= 2 && !d.blocks.back().empty()) d.blocks.emplace_back();
    blank_run = 0;
    if (line[0] == '#') {
      if (!in_data) d.header.push_back(line.size() > 2 ? line.substr(2) : "");
      continue;
    }
    in_data = true;
    std::istringstream fields(line);
    std::string f;
    std::vector<double> row;
    while (fields >> f) {
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      if (end == f.c_str() || *end != '\0') {
        d.all_numeric = false;
        d.first_bad = line;
      }
      row.push_back(v);
    }
    d.blocks.back().push_back(row);
  }
  if (d.blocks.back().empty()) d.blocks.pop_back();
  return d;
}

inline std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace rainslide::test
