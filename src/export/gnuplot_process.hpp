// Finding gnuplot and running it on a script as a child process, without ever crashing the caller.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rainslide::exporter {

// The first executable regular file named `program` in the ':'-separated `path_list` (empty
// entries mean the current directory, as in POSIX sh). `program` containing '/' is checked as is.
std::optional<std::filesystem::path> find_program(std::string_view program,
                                                  std::string_view path_list);
// `gnuplot` on $PATH, or nullopt.
std::optional<std::filesystem::path> find_gnuplot();

struct GnuplotRun {
  bool ok = false;          // started, exited with status 0 within the timeout
  int exit_status = -1;     // exit code; -1 when it could not start, was killed or timed out
  std::string output;       // what gnuplot wrote on stdout and stderr (warnings, errors)
  std::string error;        // why it failed, in one sentence; empty when ok
};

// Runs `gnuplot SCRIPT` with `dir` as the working directory (scripts name their data files
// relative to their own folder). Never throws for a missing or failing gnuplot: the reason is in
// the result. A run longer than `timeout` is killed.
// The same for any program with its arguments (ffmpeg for a video); messages name the program.
GnuplotRun run_program(const std::filesystem::path& program, const std::filesystem::path& dir,
                       const std::vector<std::string>& args, std::chrono::milliseconds timeout);
GnuplotRun run_gnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& dir,
                       const std::string& script, std::chrono::milliseconds timeout);

}  // namespace rainslide::exporter
