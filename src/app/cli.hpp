// The command line: what the user asked for, parsed and checked, before anything runs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/animate.hpp"
#include "app/runner.hpp"
#include "app/sweep.hpp"

namespace rainslide::app {

// Exit statuses (README "Exit status").
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;       // anything else that went wrong
inline constexpr int kExitUsage = 2;         // bad command line or parameter
inline constexpr int kExitScriptError = 3;   // the scenario script failed
inline constexpr int kExitNumerical = 4;     // the engine could not integrate a step
inline constexpr int kExitOutput = 5;        // an output folder or file could not be written
inline constexpr int kExitInterrupted = 130; // Ctrl-C

enum class Mode { kLive, kRun, kPlot, kParams, kSweep, kAnimate };

struct CliRequest {
  Mode mode = Mode::kLive;
  RunOptions run;
  bool plots = false;                          // run: write plots at the end
  bool quiet = false;                          // run: no progress bar, no summary
  double save_at = -1;                         // run: [time] write save_file when the rain
  std::filesystem::path save_file;             //   clock reaches this (< 0: never)
  std::filesystem::path resume_file;           // resume the run a snapshot file saved
  std::vector<std::filesystem::path> plot_dirs;  // plot: run folders (several: comparison)
  std::vector<std::string> plot_labels;
  std::filesystem::path plot_out;              // plot: where (default DIR/plots or FIRST/comparison)
  bool plot_log_energy = false;                // plot: kinetic energy on a log axis
  std::string plot_clock = "dynamics";         // plot: time axis of the time series
  SweepRequest sweep;                          // sweep: the points and where they go
  AnimateRequest animate;                      // animate: the folder, the range, the view
  double branch_at = -1;                       // [time] fork a lane B at this rain time; < 0: none
  std::string branch_code;                     // the Lua line lane B runs there
};

// False when parsing ends the program (help, version, usage error): `exit_code` then holds the
// status, and the message has been printed.
bool parse_command_line(int argc, char** argv, CliRequest& request, int& exit_code);

// Where the app's own Lua library is: $RAINSLIDE_LUA_DIR, then <exe>/../share/rainslide/lua,
// then the source tree's lua/.
std::filesystem::path find_lua_dir();

std::string version_string();

// Where a run writes without --out: runs/<the scenario's stem>.
std::filesystem::path default_out_dir(const std::string& scenario);

}  // namespace rainslide::app
