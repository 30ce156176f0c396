// `rainslide sweep`: the Cartesian product of parameter values and seeds, each point one
// headless `rainslide run` in a folder of its own, run N at a time, resumable; or the same
// points as a command list for GNU Parallel / a Slurm job array, collected afterwards
// (docs/sweeps.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "export/sweep_summary.hpp"

namespace rainslide::app {

struct SweepRequest {
  std::string scenario;                 // a preset or a .lua file
  std::vector<std::string> vary;        // NAME=FROM:TO:STEP or NAME=v1,v2,... (repeatable)
  std::string seeds;                    // "1..20", "1,4,9" or "7"; "": the sweep file's, or 1
  double until = -1;                    // [time] rain clock; < 0: the scenario's
  std::vector<std::string> sets;        // --set KEY=VALUE, the same for every point
  std::string reading;                  // --reading, or "" for the scenario's
  int jobs = 0;                         // runs at once; 0: every core
  std::filesystem::path out_dir;        // the sweep folder (runs/, logs/, sweep.csv, plots/)
  bool emit = false;                    // write the command list and a Slurm script instead
  bool collect = false;                 // build sweep.csv and the plots from out_dir's folders
  std::filesystem::path lua_dir;        // the app's Lua library, for a sweep file's require
};

// One varied parameter and its values, as the runs get them (text, so a value is exactly what
// the point's --set says).
struct SweepAxis {
  std::string name;
  std::vector<std::string> values;
};

struct SweepPlan {
  std::filesystem::path binary;         // this rainslide, absolute
  std::string scenario;                 // a preset name, or the scenario file made absolute
  double until = -1;
  std::vector<std::string> sets;
  std::string reading;
  std::vector<SweepAxis> axes;
  std::vector<std::uint64_t> seeds;
  std::vector<exporter::SweepPoint> points;  // the product, the last axis fastest, seeds last
  std::string sweep_file;               // the sweep file (absolute) whose summary(run) adds figures
};

// "35:45:5" -> 35, 40, 45 (TO included when on the grid, to 1e-9 of STEP); "a,b,c" -> a, b, c.
// Throws std::invalid_argument naming the option and what is wrong.
SweepAxis parse_axis(const std::string& spec);
// "1..20", "1,4,9", "7". Throws std::invalid_argument.
std::vector<std::uint64_t> parse_seeds(const std::string& spec);
// A sweep file (a .lua whose top level calls sweep{}) fills in what the command line left out:
// its vary first, then the command line's; its seeds, horizon, reading unless given; its set{}
// before the command line's --set. A plain scenario file or a preset is left as it is. Throws
// script::ScriptError (the file fails) or std::invalid_argument.
SweepRequest with_sweep_file(SweepRequest request, std::string& sweep_file);
// Checks every point's parameters (names, values, the engine's rules) before anything runs.
// Throws std::invalid_argument naming the point and the parameter.
SweepPlan make_plan(const SweepRequest& request);

// The point's command line: binary, run, scenario, its options, --out DIR/runs/<point>, -q.
std::vector<std::string> point_command(const SweepPlan& plan, const exporter::SweepPoint& point,
                                       const std::filesystem::path& dir);
// A POSIX shell word for text (single quotes when needed).
std::string shell_quote(const std::string& text);

// The whole subcommand; returns the exit status (docs/sweeps.md).
int run_sweep_command(const SweepRequest& request, std::ostream& out, std::ostream& err);

}  // namespace rainslide::app
