// Headless runs: signal-safe stop flag, progress on stderr only when it is a terminal.
#include "app/headless.hpp"

#include "app/snapshot_file.hpp"
#include "app/terminal_text.hpp"
#include "export/plots.hpp"
#include "export/run_folder.hpp"
#include "tui/views.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <vector>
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

std::string write_lane_comparison(const Runner& a, const Runner& b, const std::string& what) {
  try {
    const std::vector<exporter::RunData> runs{exporter::read_run_folder(a.options().out_dir),
                                              exporter::read_run_folder(b.options().out_dir)};
    exporter::PlotOptions options;
    const auto& dir = a.options().out_dir;
    // Beside the two folders when they are DIR/A and DIR/B, else under A (as `rainslide plot`).
    options.out_dir = dir.parent_path() == b.options().out_dir.parent_path() && dir.filename() == "A"
                          ? dir.parent_path() / "comparison"
                          : dir / "comparison";
    const exporter::PlotReport report = exporter::write_comparison(runs, {"lane A", "lane B (" + what + ")"}, options);
    return "comparison: " + std::to_string(report.written.size()) + " files in " +
           options.out_dir.string();
  } catch (const std::exception& error) {
    return std::string("comparison failed: ") + error.what();
  }
}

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
  if (o.removed > 0) out << "  removed by cuts " << o.removed << " (counted among those that left)\n";
  for (const std::string& line : assets_summary(sim)) out << "  asset " << escape_controls(line) << "\n";
  if (!runner.options().out_dir.empty())
    out << "  outputs in " << escape_controls(runner.options().out_dir.string())
        << "/ (timeseries.csv, events.csv, "
        << "triggers.csv, particles.csv, run.json)\n";
}

namespace {

std::string clock_text(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", t);
  return text;
}

// One lane of a headless run: the run itself, or after a fork its second lane ("B").
struct Lane {
  Runner* runner = nullptr;
  std::unique_ptr<Runner> owned;  // B's (A is the caller's)
  char tag = 'A';
  std::string what;               // B: how it differs
  std::size_t log_printed = 0;    // sequence number of the next line to print
  bool more = true;
};

}  // namespace

int run_headless(Runner& runner, bool plots, bool quiet, std::ostream& out, std::ostream& err,
                 const SaveAt& save, const BranchPlan& branch) {
  const StopSignals signals;
  bool save_due = save.time >= 0, save_failed = false;
  auto save_if_due = [&] {  // after the step that reaches T (a resume may start past it); lane A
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
  std::vector<Lane> lanes;
  lanes.push_back({&runner, nullptr, 'A', ""});
  bool tagged = branch.at >= 0;  // lines carry their lane's tag once there are (or will be) two
  bool branch_pending = branch.at >= 0;
  bool refused = false;  // a second fork was refused (said once)
  std::size_t said = 0, said_dropped = 0;  // [bytes] of say() text shown, and not shown
  auto print_log = [&] {
    for (Lane& lane : lanes) {
      const auto& log = lane.runner->log();
      for (lane.log_printed = std::max(lane.log_printed, log.first()); lane.log_printed < log.end();
           ++lane.log_printed) {
        const auto& line = log.at(lane.log_printed);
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
        const bool problem =
            line.kind == LogLine::Kind::kError || line.kind == LogLine::Kind::kWarning;
        std::ostream& to = problem ? err : out;
        if (tagged) to << '[' << lane.tag << "] ";
        to << "[t = " << line.rain_time << "] " << escape_controls(line.text) << '\n';
      }
    }
  };
  auto add_lane = [&](std::unique_ptr<Runner> lane, const std::string& what) {
    lane->log(LogLine::Kind::kInfo, "lane B: " + what + "; its files in " +
                                        lane->options().out_dir.string());
    Lane b{lane.get(), std::move(lane), 'B', what};
    // (The replay's own lines are details, for B's log.txt only.)
    lanes.push_back(std::move(b));
    tagged = true;
  };
  bool interrupted = false;
  int fork_failed = 0;
  while (!interrupted && std::any_of(lanes.begin(), lanes.end(), [](const Lane& l) { return l.more; })) {
    // In lockstep: one step of each lane in turn, so both are on the same dynamics clock.
    for (std::size_t k = 0; k < lanes.size(); ++k) {
      Lane& lane = lanes[k];
      if (!lane.more) continue;
      lane.more = lane.runner->step();
      if (k == 0 && lane.more) save_if_due();
      const auto request = lane.runner->take_fork_request();
      const auto& o = lane.runner->simulation().observables();
      try {
        if (k == 0 && branch_pending && lane.more && o.rain_time >= branch.at) {
          branch_pending = false;
          add_lane(lane.runner->fork(LuaLine{branch.code}, {}, branch.out_dir),
                   branch.code + " from t = " + clock_text(o.rain_time));
        } else if (request && lanes.size() == 1 && lane.more) {
          add_lane(lane.runner->fork(*request),
                   "branch() " + (request->label.empty() ? std::string("call ") + std::to_string(request->ordinal)
                                                         : "'" + request->label + "'") +
                       " from t = " + clock_text(o.rain_time));
        } else if (request && !refused) {
          refused = true;
          lane.runner->log(LogLine::Kind::kWarning,
                           "branch(): a run has two lanes at most; this call forked nothing");
        }
      } catch (const std::exception& error) {
        lane.runner->log(LogLine::Kind::kError, std::string("fork failed: ") + error.what());
        fork_failed = kExitFailure;
      }
      if (g_stop_signal) {
        for (Lane& l : lanes) l.runner->finish(RunStatus::kInterrupted);
        interrupted = true;
        break;
      }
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
  save_if_due();  // the last step (T at the horizon)
  print_log();
  if (said_dropped > 0)
    out << said_dropped << " more bytes of say() output not shown"
        << (runner.options().out_dir.empty()
                ? std::string(" (no output folder)")
                : " (" + escape_controls((runner.options().out_dir / "log.txt").string()) +
                      " keeps the first 64 MiB)")
        << '\n';
  if (branch_pending)
    err << "--branch-at " << branch.at << ": the run ended at t = "
        << runner.simulation().observables().rain_time << ", before the branch\n";
  for (const Lane& lane : lanes) {
    const Runner& r = *lane.runner;
    if (r.status() == RunStatus::kInterrupted && r.output_error().empty())
      err << "interrupted: outputs so far are in " << escape_controls(r.options().out_dir.string())
          << "\n";
    if (plots && !r.options().out_dir.empty())
      out << (tagged ? std::string("[") + lane.tag + "] " : "") << escape_controls(lane.runner->export_now())
          << '\n';
    if (!quiet) {
      if (tagged) out << "lane " << lane.tag << ": ";
      print_summary(r, out);
    }
  }
  if (plots && lanes.size() == 2 && !runner.options().out_dir.empty() &&
      !lanes[1].runner->options().out_dir.empty())
    out << escape_controls(write_lane_comparison(*lanes[0].runner, *lanes[1].runner, lanes[1].what))
        << '\n';
  // The worst of the lanes: an output failure first, then A's status, then B's.
  for (const Lane& lane : lanes)
    if (!lane.runner->output_error().empty()) return kExitOutput;  // the reason is in the log
  if (save_failed) return kExitOutput;  // the reason is above
  for (const Lane& lane : lanes)
    if (const int code = exit_code_for(lane.runner->status()); code != kExitOk) return code;
  if (branch_pending) return kExitUsage;
  return fork_failed;
}

}  // namespace rainslide::app
