// Headless runs: signal-safe stop flag, progress on stderr only when it is a terminal.
#include "app/headless.hpp"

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

// The first signal asks the run to end; a second means the user will not wait for it (the run
// is stuck in a long C call, or ending takes too long): exit at once. Async-signal-safe calls
// only.
extern "C" void rainslide_headless_on_signal(int signal) {
  if (g_stop_signal != 0) {
    constexpr char kMessage[] = "\nrainslide: second signal: exit at once\n";
    [[maybe_unused]] const auto n = write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    _exit(128 + signal);
  }
  g_stop_signal = signal;
}

// say() text shown on the terminal per run; the rest is counted (log.txt keeps it), so a
// script that says in a loop cannot flood the terminal or a pipe.
constexpr std::size_t kSayBytesShown = 1u << 20;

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

StopSignals::StopSignals() {
  previous_int_ = std::signal(SIGINT, rainslide_headless_on_signal);
  previous_term_ = std::signal(SIGTERM, rainslide_headless_on_signal);
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

bool stop_requested() { return g_stop_signal != 0; }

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

int run_headless(Runner& runner, bool plots, bool quiet, std::ostream& out, std::ostream& err) {
  const StopSignals signals;
  const bool progress = !quiet && isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto last_draw = start;
  std::size_t log_printed = 0;  // sequence number of the next line to print
  std::size_t said = 0, said_dropped = 0;  // [bytes] of say() text shown, and not shown
  auto print_log = [&] {
    const auto& log = runner.log();
    for (log_printed = std::max(log_printed, log.first()); log_printed < log.end(); ++log_printed) {
      const auto& line = log.at(log_printed);
      // Events are in the catalog, details in DIR/log.txt.
      if (line.kind == LogLine::Kind::kEvent || line.kind == LogLine::Kind::kDetail) continue;
      if (line.kind == LogLine::Kind::kScript) {
        if (said_dropped > 0 || said + line.text.size() + 1 > kSayBytesShown) {
          said_dropped += line.text.size() + 1;
          continue;
        }
        said += line.text.size() + 1;
      }
      if (progress) err << '\r' << std::string(100, ' ') << '\r';
      const bool problem = line.kind == LogLine::Kind::kError || line.kind == LogLine::Kind::kWarning;
      (problem ? err : out) << "[t = " << line.rain_time << "] " << escape_controls(line.text)
                            << '\n';
    }
  };
  while (runner.step()) {
    if (g_stop_signal) {
      runner.finish(RunStatus::kInterrupted);
      break;
    }
    print_log();  // every step: lines leave the bounded log before the next (say() floods)
    if ((runner.simulation().observables().step & 255) == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (progress && now - last_draw > std::chrono::milliseconds(200)) {
        draw_progress(err, runner, std::chrono::duration<double>(now - start).count());
        last_draw = now;
      }
    }
  }
  if (progress) err << '\r' << std::string(100, ' ') << '\r' << std::flush;
  print_log();
  if (said_dropped > 0)
    out << said_dropped << " more bytes of say() output not shown"
        << (runner.options().out_dir.empty()
                ? std::string(" (no output folder)")
                : " (" + escape_controls((runner.options().out_dir / "log.txt").string()) +
                      " keeps the first 64 MiB)")
        << '\n';
  if (runner.status() == RunStatus::kInterrupted && runner.output_error().empty())
    err << "interrupted: outputs so far are in "
        << escape_controls(runner.options().out_dir.string()) << "\n";
  if (plots && !runner.options().out_dir.empty())
    out << escape_controls(runner.export_now()) << '\n';
  if (!quiet) print_summary(runner, out);
  if (!runner.output_error().empty()) return kExitOutput;  // the reason is in the log above
  return exit_code_for(runner.status());
}

}  // namespace rainslide::app
