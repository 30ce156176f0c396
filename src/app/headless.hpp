// `rainslide run`: the runner loop without a screen, with a progress bar and a summary.
#pragma once

#include <iosfwd>

#include "app/cli.hpp"
#include "app/runner.hpp"

namespace rainslide::app {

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

// Runs to the horizon (or Ctrl-C / SIGTERM), finishing the outputs; returns the exit status.
int run_headless(Runner& runner, bool plots, bool quiet, std::ostream& out, std::ostream& err);

// Exit status for a finished run.
int exit_code_for(RunStatus status);

// Short summary: events, particles moved and left, where outputs went.
void print_summary(const Runner& runner, std::ostream& out);

}  // namespace rainslide::app
