// Headless runs: signal-safe stop flag, progress on stderr only when it is a terminal.
#include "app/headless.hpp"

#include "app/snapshot_file.hpp"
#include "app/terminal_text.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iomanip>
#include <ostream>

namespace rainslide::app {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;  // set by the handler only
extern "C" void rainslide_headless_on_signal(int signal) { g_stop_signal = signal; }

// Installs the handlers for its lifetime and restores the previous ones.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    previous_int_ = std::signal(SIGINT, rainslide_headless_on_signal);
    previous_term_ = std::signal(SIGTERM, rainslide_headless_on_signal);
  }
  ~StopSignals() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  void (*previous_int_)(int) = nullptr;
  void (*previous_term_)(int) = nullptr;
};

void draw_progress(std::ostream& err, const Runner& runner, double seconds) {
  const auto& o = runner.simulation().observables();
  const double fraction = std::min(1.0, o.rain_time / runner.until());
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  err << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
      << std::string(static_cast<std::size_t>(kWidth - filled), ' ') << "] t = " << std::fixed
      << std::setprecision(1) << o.rain_time << " / " << runner.until() << "  events "
      << o.events << "  moving " << o.moving << "  left " << o.left << "  " << seconds << " s  "
      << std::defaultfloat << std::flush;
}

}  // namespace

int exit_code_for(RunStatus status) {
  switch (status) {
    case RunStatus::kCompleted: return kExitOk;
    case RunStatus::kInterrupted: return kExitInterrupted;
    case RunStatus::kScriptError: return kExitScriptError;
    case RunStatus::kNumericalError: return kExitNumerical;
    case RunStatus::kRunning: return kExitFailure;
  }
  return kExitFailure;
}

void print_summary(const Runner& runner, std::ostream& out) {
  const auto& sim = runner.simulation();
  const auto& o = sim.observables();
  int moved = 0;
  for (int i = 0; i < sim.particles().size(); ++i) moved += sim.particles().last_event[i] >= 0;
  out << "scenario " << escape_controls(runner.scenario_name()) << ", seed " << runner.seed() << ": rain clock t = "
      << o.rain_time << ", dynamics clock t = " << o.dynamics_time << "\n"
      << "  events " << o.events << ", triggers " << o.triggered << ", particles moved " << moved
      << " of " << sim.particles().size() << ", left the slope " << o.left << "\n";
  if (!runner.options().out_dir.empty())
    out << "  outputs in " << escape_controls(runner.options().out_dir.string())
        << "/ (timeseries.csv, events.csv, "
        << "triggers.csv, particles.csv, run.json)\n";
}

int run_headless(Runner& runner, bool plots, bool quiet, std::ostream& out, std::ostream& err,
                 const SaveAt& save) {
  const StopSignals signals;
  bool save_due = save.time >= 0, save_failed = false;
  auto save_if_due = [&] {  // after the step that reaches T (a resume may start past it)
    if (!save_due || runner.simulation().observables().rain_time < save.time - 1e-9) return;
    save_due = false;
    try {
      save_snapshot_file(save.file, runner);
      out << "[t = " << runner.simulation().observables().rain_time << "] saved "
          << escape_controls(save.file.string()) << " (rainslide run --resume "
          << escape_controls(save.file.string()) << " continues from here)\n";
    } catch (const std::exception& error) {
      save_failed = true;
      err << "rainslide: --save-at: " << escape_controls(error.what()) << '\n';
    }
  };
  save_if_due();
  const bool progress = !quiet && isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto last_draw = start;
  std::size_t log_printed = 0;  // sequence number of the next line to print
  auto print_log = [&] {
    const auto& log = runner.log();
    for (log_printed = std::max(log_printed, log.first()); log_printed < log.end(); ++log_printed) {
      const auto& line = log.at(log_printed);
      // Events are in the catalog, details in DIR/log.txt.
      if (line.kind == LogLine::Kind::kEvent || line.kind == LogLine::Kind::kDetail) continue;
      if (progress) err << '\r' << std::string(100, ' ') << '\r';
      const bool problem = line.kind == LogLine::Kind::kError || line.kind == LogLine::Kind::kWarning;
      (problem ? err : out) << "[t = " << line.rain_time << "] " << escape_controls(line.text)
                            << '\n';
    }
  };
  while (runner.step()) {
    save_if_due();
    if (g_stop_signal) {
      runner.finish(RunStatus::kInterrupted);
      break;
    }
    if ((runner.simulation().observables().step & 255) == 0) {
      print_log();
      const auto now = std::chrono::steady_clock::now();
      if (progress && now - last_draw > std::chrono::milliseconds(200)) {
        draw_progress(err, runner, std::chrono::duration<double>(now - start).count());
        last_draw = now;
      }
    }
  }
  save_if_due();  // the last step (T at the horizon)
  if (progress) err << '\r' << std::string(100, ' ') << '\r' << std::flush;
  print_log();
  if (runner.status() == RunStatus::kInterrupted && runner.output_error().empty())
    err << "interrupted: outputs so far are in "
        << escape_controls(runner.options().out_dir.string()) << "\n";
  if (plots && !runner.options().out_dir.empty())
    out << escape_controls(runner.export_now()) << '\n';
  if (!quiet) print_summary(runner, out);
  if (!runner.output_error().empty() || save_failed) return kExitOutput;  // the reason is above
  return exit_code_for(runner.status());
}

}  // namespace rainslide::app
