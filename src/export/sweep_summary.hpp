// A sweep's table and plots: one summary row per point (a run folder), sweep.csv, and each
// summary figure against each varied parameter as the mean over seeds with a 95 % t-interval
// (docs/sweeps.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "export/plots.hpp"
#include "export/run_folder.hpp"

namespace rainslide::exporter {

// The figures of one run that a sweep compares. NaN: not available (no trigger, nothing to fit,
// the run failed first).
struct RunFigures {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double first_trigger_time = kNone;  // [time] rain clock of the first trigger
  double events = kNone;              // avalanches
  double moved = kNone;               // distinct particles that triggered
  double left = kNone;                // particles that left the slope
  double max_kinetic_energy = kNone;  // [energy] over the time series
  double size_alpha = kNone, size_alpha_err = kNone;          // discrete power-law MLE of sizes
  double interval_alpha = kNone, interval_alpha_err = kNone;  // power-law MLE of trigger intervals
  double final_min_fs = kNone;        // least infinite-slope FS at the end
  double wall_seconds = kNone;        // [s] run.json (the one column that differs run to run)
  double eq18_trigger_time = kNone;   // [time] Eq. 18 for the run's parameters (friction_driver
                                      // "time" only: an isolated particle's trigger time)
  engine::Units units = engine::Units::kModel;  // what the figures with a unit are read in
};
RunFigures run_figures(const RunData& run);

// One point of a sweep: its folder name, the varied parameters as given, its seed and outcome.
struct SweepPoint {
  std::string name;
  std::vector<std::pair<std::string, std::string>> values;  // parameter, value text
  std::uint64_t seed = 0;
  std::string status = "missing";  // run.json's, or "missing" (never ran / not finished)
  int exit_code = -1;              // as `rainslide run` exits with that status; -1 when missing
  std::string reason;              // run.json's message when it did not complete
  RunFigures figures;
  std::vector<std::pair<std::string, double>> extra;  // a sweep file's summary(run), by name
};

// The summary figures' names, in sweep.csv's order (after point, the parameters, seed, status,
// exit_code, reason).
const std::vector<std::string>& figure_names();
double figure(const RunFigures& f, const std::string& name);

// sweep.csv: a header, then one row per point in the given order; the points' extra figures
// follow the built-in ones, one column per name any point has (sorted). Throws OutputError.
void write_sweep_csv(const std::filesystem::path& file, const std::vector<std::string>& varied,
                     const std::vector<SweepPoint>& points);

// FIGURE_vs_PARAMETER.{dat,gp,png} in options.out_dir for every figure and varied parameter:
// the completed points grouped by the other parameters' values, mean over seeds and a 95 %
// t-interval per value; first_trigger_time vs slope_angle also draws Eq. 18 when the runs have
// it. A figure no point has is noted and skipped.
PlotReport write_sweep_plots(const std::vector<std::string>& varied,
                             const std::vector<SweepPoint>& points, const PlotOptions& options);

}  // namespace rainslide::exporter
