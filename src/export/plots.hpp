// The paper's figures from a run folder (or several): .dat + standalone .gp + .png per plot.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "export/gnuplot_script.hpp"
#include "export/run_folder.hpp"

namespace rainslide::exporter {

// Which clock a time axis or the trigger intervals use; see docs/model.md "Time-scale separation
// (Sec. 3.1) and the two clocks".
enum class Clock { kRain, kDynamics };

struct PlotOptions {
  std::filesystem::path out_dir;          // created when absent; unwritable: std::runtime_error
  bool render = true;                     // run gnuplot on every script when it is found
  std::optional<std::filesystem::path> gnuplot;  // executable to use; unset: `gnuplot` on $PATH
  std::chrono::milliseconds gnuplot_timeout{60000};  // per script
  ScriptStyle style;                      // 1280 x 800 px, 16 pt by default
  // Default time axis of the time-series scripts (`clock` variable): the dynamics clock, as the
  // live view's strip chart, so an avalanche has its own time course instead of a spike.
  Clock clock = Clock::kDynamics;
  // The clock of the trigger intervals: the rain clock, the slow loading between failures.
  Clock interval_clock = Clock::kRain;
  bool energy_log_y = false;              // kinetic energy on a log axis (`logy` variable)
  std::size_t energy_bins = 0;            // linear bins of the KE distribution; 0: Sturges
  std::size_t interval_bins = 0;          // log bins of the trigger intervals; 0: Sturges
  std::size_t size_bins = 0;              // log bins of the event sizes; 0: Sturges
  std::size_t power_law_bootstrap = 250;  // CSN goodness-of-fit sets (intervals and event
                                          // sizes); 0: no p-value
  std::optional<double> size_x_min;       // [particles] fixed x_min (whole, >= 1) of the event
                                          // sizes' discrete power law; unset: minimum KS
};

struct PlotReport {
  std::vector<std::filesystem::path> written;  // every .dat, .gp and .png, in order
  std::vector<std::string> notes;              // skipped plots, refused fits, gnuplot problems
  bool rendered = false;                       // gnuplot was found and run
};

// Plots of one run, each NAME.dat + NAME.gp (+ NAME.png): energy, energy_distribution,
// trigger_intervals, positions, moving, friction, mean_velocity, water, stability, event_sizes,
// aftershocks, and trigger_vs_slope when run.trigger_vs_slope is present. Axes and .dat columns
// carry the run's units (params "units": cgs symbols, or "model units"). A plot whose input is
// absent or empty (water and stability: a folder without the water model's columns, or a run
// without water) is skipped with a note; a fit the stats layer refuses is a note in the .dat
// header, the plot and the report, and no line is drawn. Throws std::runtime_error naming
// out_dir when it cannot be created or written.
PlotReport write_plots(const RunData& run, const PlotOptions& options);

// Overlays of several runs: compare_energy (Figs. 11, 14), compare_positions (Fig. 12, the first
// run as the grey reference), compare_moving (Fig. 13), compare_mean_velocity (Fig. 15),
// compare_trigger_intervals (Fig. 17), compare_water, compare_stability. `labels` name the runs
// in legends (e.g. "Sim 1"); runs in different units are named so in every legend entry and a
// note. Throws std::invalid_argument when the sizes differ or fewer than one run is given.
PlotReport write_comparison(const std::vector<RunData>& runs, const std::vector<std::string>& labels,
                            const PlotOptions& options);

// What to tell a user without gnuplot: how to render the scripts of `dir` later.
std::string render_instructions(const std::filesystem::path& dir);

}  // namespace rainslide::exporter
