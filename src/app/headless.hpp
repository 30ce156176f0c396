// `rainslide run`: the runner loop without a screen, with a progress bar and a summary.
#pragma once

#include <filesystem>
#include <iosfwd>

#include "app/cli.hpp"
#include "app/runner.hpp"

namespace rainslide::app {

// --save-at T FILE: a snapshot file written once the rain clock reaches T (< 0: none).
struct SaveAt {
  double time = -1;
  std::filesystem::path file;
};

// Runs to the horizon (or Ctrl-C / SIGTERM), finishing the outputs; returns the exit status
// (5 when the snapshot file of `save` could not be written: the run went on).
int run_headless(Runner& runner, bool plots, bool quiet, std::ostream& out, std::ostream& err,
                 const SaveAt& save = {});

// Exit status for a finished run.
int exit_code_for(RunStatus status);

// Short summary: events, particles moved and left, where outputs went.
void print_summary(const Runner& runner, std::ostream& out);

}  // namespace rainslide::app
