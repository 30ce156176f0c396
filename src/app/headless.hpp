// `rainslide run`: the runner loop without a screen, with a progress bar and a summary.
#pragma once

#include <iosfwd>

#include "app/cli.hpp"
#include "app/runner.hpp"

namespace rainslide::app {

// Runs to the horizon (or Ctrl-C / SIGTERM), finishing the outputs; returns the exit status.
int run_headless(Runner& runner, bool plots, bool quiet, std::ostream& out, std::ostream& err);

// Exit status for a finished run.
int exit_code_for(RunStatus status);

// Short summary: events, particles moved and left, where outputs went.
void print_summary(const Runner& runner, std::ostream& out);

}  // namespace rainslide::app
