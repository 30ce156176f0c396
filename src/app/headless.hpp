// `rainslide run`: the runner loop without a screen, with a progress bar and a summary.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "app/cli.hpp"
#include "app/runner.hpp"

namespace rainslide::app {

// `--branch-at T --branch CODE`: when the rain clock reaches T, fork a lane B that runs CODE
// (a Lua line) there and writes to out_dir; at < 0: none.
struct BranchPlan {
  double at = -1;  // [time] rain clock
  std::string code;
  std::filesystem::path out_dir;
};

// SIGINT and SIGTERM for a headless run, for the object's lifetime (install it before the
// Runner, so that the scenario's top level and on_start are covered too). The first signal
// asks the run to end: stop_requested() turns true, the run ends after the step, and a
// callback running ends at once (RunOptions::interrupt_requested). A second signal exits at
// once with 128 + its number, even from inside a long C call.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  void (*previous_int_)(int) = nullptr;
  void (*previous_term_)(int) = nullptr;
};

// Whether a stop signal arrived (a plain function, for RunOptions::interrupt_requested).
bool stop_requested();

// --save-at T FILE: a snapshot file written once the rain clock reaches T (< 0: none).
struct SaveAt {
  double time = -1;
  std::filesystem::path file;
};

// Runs to the horizon (or Ctrl-C / SIGTERM), finishing the outputs; returns the exit status
// (5 when the snapshot file of `save` could not be written: the run went on). A fork (the
// plan, or the scenario's branch()) adds lane B, stepped in lockstep with the run; the exit
// status is the worse of the two lanes'.
int run_headless(Runner& runner, bool plots, bool quiet, std::ostream& out, std::ostream& err,
                 const SaveAt& save = {}, const BranchPlan& branch = {});
// Comparison plots of two lanes' folders (DIR/comparison for DIR/A and DIR/B, else under A's
// folder), lane B labelled with what differs; returns a line saying where they went or why
// not. Never throws.
std::string write_lane_comparison(const Runner& a, const Runner& b, const std::string& what);

// Exit status for a finished run.
int exit_code_for(RunStatus status);

// Short summary: events, particles moved and left, where outputs went.
void print_summary(const Runner& runner, std::ostream& out);

}  // namespace rainslide::app
