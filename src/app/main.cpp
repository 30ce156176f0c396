// rainslide: the live view, `run` (headless), `plot` (re-plot run folders), `animate`, `params`.
#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>

#include "app/animate.hpp"
#include "app/cli.hpp"
#include "app/headless.hpp"
#include "app/live.hpp"
#include "app/terminal_text.hpp"
#include "app/runner.hpp"
#include "app/snapshot.hpp"
#include "app/snapshot_file.hpp"
#include "engine/param_table.hpp"
#include "engine/units.hpp"
#include "export/plots.hpp"
#include "export/run_folder.hpp"
#include "script/scenario.hpp"
#include "tui/terminal.hpp"

namespace app = rainslide::app;
namespace engine = rainslide::engine;
namespace exporter = rainslide::exporter;

namespace {

// The non-interactive bare command runs this far, so it stays quick.
constexpr double kSummaryHorizon = 1500;  // past the first avalanches of Sim 1 (t ~ 1060)

// The bare command's runs (the live view, or its headless fallback) go under the user's data
// folder, time-stamped, never into the current folder (often a source checkout):
// $XDG_DATA_HOME/rainslide/runs/<scenario>-YYYYMMDD-HHMMSS (~/.local/share/...); without a
// home, runs/<scenario> as `rainslide run` does.
std::filesystem::path live_out_dir(const std::string& scenario) {
  std::filesystem::path base;
  if (const char* data = std::getenv("XDG_DATA_HOME"); data && *data == '/') base = data;
  else if (const char* home = std::getenv("HOME"); home && *home == '/')
    base = std::filesystem::path(home) / ".local" / "share";
  else return app::default_out_dir(scenario);
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  const auto dir = base / "rainslide" / "runs" /
                   (std::filesystem::path(scenario).stem().string() + "-" + stamp);
  std::error_code ec;
  return std::filesystem::exists(dir, ec) ? app::next_free_folder(dir) : dir;
}

// Builds a runner (a fresh one, or one resumed from a snapshot file), turning each kind of
// failure into its message and exit status.
std::unique_ptr<app::Runner> make_runner(const app::CliRequest& request, int& exit_code) {
  try {
    if (request.resume_file.empty()) return std::make_unique<app::Runner>(request.run);
    const bool progress = !request.quiet && isatty(STDERR_FILENO);
    auto runner = app::resume(request.resume_file, request.run, [&](std::int64_t done, std::int64_t total) {
      if (progress) std::cerr << "\rresuming: replaying step " << done << " of " << total << std::flush;
    });
    if (progress) std::cerr << '\n';
    return runner;
  } catch (const app::SnapshotFileError& error) {  // before ScriptError: both are runtime_errors
    std::cerr << "rainslide: " << app::escape_controls(error.what()) << '\n';
    exit_code = app::kExitUsage;
  } catch (const rainslide::script::ScriptError& error) {
    // The script's own words reach the terminal escaped (a scenario may print anything).
    std::cerr << "rainslide: " << app::escape_controls(error.what()) << '\n';
    if (!error.traceback().empty()) std::cerr << app::escape_controls(error.traceback()) << '\n';
    exit_code = app::kExitScriptError;
  } catch (const rainslide::script::Interrupted& interruption) {  // in the top level or on_start
    std::cerr << "rainslide: " << app::escape_controls(interruption.what()) << '\n';
    exit_code = app::kExitInterrupted;
  } catch (const std::invalid_argument& error) {
    std::cerr << "rainslide: " << app::escape_controls(error.what()) << '\n';
    exit_code = app::kExitUsage;
  } catch (const engine::NumericalError& error) {  // a --from frame with values past a double
    std::cerr << "rainslide: numerical failure: " << app::escape_controls(error.what()) << '\n';
    exit_code = app::kExitNumerical;
  } catch (const std::exception& error) {
    std::cerr << "rainslide: " << app::escape_controls(error.what()) << '\n';
    exit_code = app::kExitOutput;
  }
  return nullptr;
}

int print_params() {
  const engine::Params defaults;
  std::cout << "Defaults: Simulation 1 under the " << engine::kDefaultReading << " reading, units "
            << engine::units_name(defaults.units) << "\n\n";
  std::cout << std::left << std::setw(30) << "name" << std::setw(18) << "default" << std::setw(14)
            << "unit" << "run-time  meaning\n";
  for (const auto& info : engine::param_table()) {
    const std::string unit = engine::unit_label(defaults.units, info.unit);
    std::cout << std::setw(30) << info.name << std::setw(18)
              << engine::param_to_string(engine::get_param(defaults, info.name)) << std::setw(14)
              << (unit.empty() ? "-" : unit) << std::setw(10) << (info.runtime ? "yes" : "no")
              << info.help << '\n';
  }
  return app::kExitOk;
}

int plot_folders(const app::CliRequest& request) {
  try {
    std::vector<exporter::RunData> runs;
    for (const auto& dir : request.plot_dirs) runs.push_back(exporter::read_run_folder(dir));
    exporter::PlotOptions options;
    options.energy_log_y = request.plot_log_energy;
    options.clock = request.plot_clock == "rain" ? exporter::Clock::kRain : exporter::Clock::kDynamics;
    exporter::PlotReport report;
    if (runs.size() == 1) {
      options.out_dir = request.plot_out.empty() ? request.plot_dirs[0] / "plots" : request.plot_out;
      report = exporter::write_plots(runs[0], options);
    } else {
      // Under the first run, not the current folder (a source checkout gets no stray folder).
      options.out_dir =
          request.plot_out.empty() ? request.plot_dirs[0] / "comparison" : request.plot_out;
      std::vector<std::string> labels = request.plot_labels;
      for (std::size_t k = labels.size(); k < runs.size(); ++k)
        labels.push_back(request.plot_dirs[k].filename().string());
      report = exporter::write_comparison(runs, labels, options);
    }
    std::cout << report.written.size() << " files written to " << options.out_dir.string() << '\n';
    for (const auto& note : report.notes) std::cout << "note: " << note << '\n';
    return app::kExitOk;
  } catch (const std::exception& error) {
    std::cerr << "rainslide plot: " << app::escape_controls(error.what()) << '\n';
    return app::kExitOutput;
  }
}

}  // namespace

int main(int argc, char** argv) {
  app::CliRequest request;
  int exit_code = app::kExitOk;
  if (!app::parse_command_line(argc, argv, request, exit_code)) return exit_code;
  request.run.lua_dir = app::find_lua_dir();
  request.run.version = app::version_string();
  if (request.run.out_dir.empty() && request.resume_file.empty()) {  // a resume: the file's
    if (request.mode == app::Mode::kRun) request.run.out_dir = app::default_out_dir(request.run.scenario);
    if (request.mode == app::Mode::kLive) request.run.out_dir = live_out_dir(request.run.scenario);
  }

  switch (request.mode) {
    case app::Mode::kParams: return print_params();
    case app::Mode::kPlot: return plot_folders(request);
    case app::Mode::kAnimate: return app::run_animate_command(request.animate, std::cout, std::cerr);
    case app::Mode::kSweep:
      request.sweep.lua_dir = request.run.lua_dir;
      return app::run_sweep_command(request.sweep, std::cout, std::cerr);
    case app::Mode::kRun: {
      app::BranchPlan branch;
      if (request.branch_at >= 0) {  // both lanes inside OUT
        branch = {request.branch_at, request.branch_code, request.run.out_dir / "B"};
        request.run.out_dir /= "A";
      }
      const app::StopSignals signals;  // from before the scenario's top level runs
      request.run.interrupt_requested = app::stop_requested;
      auto runner = make_runner(request, exit_code);
      if (!runner) return exit_code;
      return app::run_headless(*runner, request.plots, request.quiet, std::cout, std::cerr,
                               {request.save_at, request.save_file}, branch);
    }
    case app::Mode::kLive: break;
  }
  if (!isatty(STDOUT_FILENO) || !isatty(STDIN_FILENO)) {
    // Not a terminal (a pipe, CI): do useful work headless and say how to get the view.
    if (request.run.until <= 0) request.run.until = kSummaryHorizon;
    const app::StopSignals signals;
    request.run.interrupt_requested = app::stop_requested;
    auto runner = make_runner(request, exit_code);
    if (!runner) return exit_code;
    const int status = app::run_headless(*runner, true, false, std::cout, std::cerr);
    std::cout << "(stdout is not a terminal, so this ran headless to t = " << runner->until()
              << "; run `rainslide` in a terminal for the live view)\n";
    return status;
  }
  request.run.script_errors_pause = true;  // in class, a script error pauses the lesson
  // Ctrl-C in the view ends a callback that is running, as between steps.
  request.run.interrupt_requested = [] { return rainslide::tui::Terminal::stop_signal() != 0; };
  auto runner = make_runner(request, exit_code);
  if (!runner) return exit_code;
  app::LiveOptions live;
  live.branch_at = request.branch_at;
  live.branch_code = request.branch_code;
  if (request.run.scenario.size() > 4 &&
      request.run.scenario.compare(request.run.scenario.size() - 4, 4, ".lua") == 0)
    live.scenario_file = request.run.scenario;
  // A resumed run reloads as the session it replayed (from its start, into a folder of its own).
  const app::RunOptions options = request.resume_file.empty() ? request.run : runner->options();
  // A reload is a new run: it writes a folder of its own next to the first (DIR.2, DIR.3 ...,
  // as a rewind does), so no run's files overwrite another's.
  live.make_runner = [options] {
    app::RunOptions fresh = options;
    if (!fresh.out_dir.empty()) fresh.out_dir = app::next_free_folder(options.out_dir);
    return std::make_unique<app::Runner>(fresh);
  };
  // Quitting the view is a normal end, whatever the run's state (errors were shown on screen).
  return app::run_live(*runner, live);
}
