// The live view's main loop: input, simulation within a time budget, redraws, reloads.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "app/runner.hpp"

namespace rainslide::app {

struct LiveOptions {
  // Watched for changes (checked about once a second); a change reloads like 'R'. Empty: none.
  std::filesystem::path scenario_file;
  // Builds a fresh Runner for reload/restart ('R' and file changes). Empty: reload unavailable.
  // May throw (e.g. a script error in the edited file): the message goes to the log and the old
  // run stays on screen, finished and paused.
  std::function<std::unique_ptr<Runner>()> make_runner;
  // Writes plots and data of the current run now ('e'); returns a one-line message saying where
  // they went (or why nothing was plotted, e.g. gnuplot missing). It is handed the runner on
  // screen (a new one after each reload). Empty: Runner::export_now(). May throw.
  std::function<std::string(Runner&)> export_now;
  double speed = -1;          // [sim time per real second] initial speed; < 0: the UI default
  bool start_paused = false;
  bool mouse = true;          // ask the terminal for mouse clicks (picking a particle)
  // --branch-at T --branch CODE: lane B forks when lane A's rain clock reaches T and runs CODE.
  double branch_at = -1;      // [time]; < 0: no planned fork
  std::string branch_code;
};

// Runs the full-screen view on the controlling terminal until the user quits ('q'), or SIGINT /
// SIGTERM / SIGHUP arrives. The terminal is restored on every exit path; exceptions (from the
// runner or the callbacks, other than those documented as logged) propagate after restoring it.
// The run is finished (outputs flushed) before returning: as kInterrupted when quit early.
// Returns 0 after 'q', 128 + signal number after a signal.
int run_live(Runner& runner, const LiveOptions& options);

}  // namespace rainslide::app
