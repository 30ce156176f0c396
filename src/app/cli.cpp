// Command-line parsing with CLI11: subcommands run, plot and params; the bare command is the view.
#include "app/cli.hpp"

#include "app/terminal_text.hpp"
#include "engine/params.hpp"
#include "script/scenario.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>

namespace rainslide::app {
namespace {

// Each option is checked as --set checks a parameter: a bad value ends the parse with the
// option, the value and the rule (exit 2), rather than running with a wrapped or ignored value.
CLI::Validator finite_positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0') return "'" + text + "' is not a number";
        if (!(value > 0) || !std::isfinite(value))
          return "'" + text + "' must be a finite number > 0";
        return {};
      },
      "NUMBER > 0");
}

// The longest horizon a run may ask for: 300 times the paper's 3000 (at the default dt, 1e8
// steps: days of computing). Beyond it a typo (1e30) would run for ever, and the dynamics-clock
// limit derived from it (10 horizons + 1000) would stop being a limit.
constexpr double kMaxHorizon = 1e6;

CLI::Validator horizon() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::string reason = finite_positive().operator()(text);
        if (!reason.empty()) return reason;
        if (std::strtod(text.c_str(), nullptr) > kMaxHorizon)
          return "'" + text + "' is longer than the longest horizon, 1e6 (300 times the paper's 3000)";
        return {};
      },
      "TIME in (0, 1e6]");
}

CLI::Validator positive_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        int value = 0;
        const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() ||
            value < 1)
          return "'" + text + "' must be a whole number in [1, 2147483647]";
        return {};
      },
      "INTEGER >= 1");
}

CLI::Validator not_empty() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return text.empty() ? "must not be empty (leave the option out for the default)" : "";
      },
      "PATH");
}

// A seed is a 64-bit unsigned integer, written in decimal: "-1" is refused, not wrapped.
std::uint64_t parse_seed(const std::string& text) {
  std::uint64_t seed = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size())
    throw std::invalid_argument("--seed " + text +
                                ": expected an integer in [0, 18446744073709551615]");
  return seed;
}

void add_run_options(CLI::App& app, CliRequest& request, std::vector<std::string>& sets,
                     std::string& seed_text) {
  RunOptions& run = request.run;
  app.add_option("--resume", request.resume_file,
                 "resume the run a snapshot file saved (--save-at, W in the view): replayed to "
                 "its step and checked, then on; the file holds the scenario and its options")
      ->check(not_empty() & CLI::ExistingFile);
  app.add_option("scenario", run.scenario,
                 "preset (default, sim1, sim1b, sim2, sim3) or a scenario file (.lua)")
      ->capture_default_str();
  app.add_option("--until,-t", run.until, "horizon on the rain clock [time] (default: the scenario's)")
      ->check(horizon());
  app.add_option("--out,-o", run.out_dir, "output folder (default: runs/<scenario>)")
      ->check(not_empty());
  app.add_option("--seed,-s", seed_text, "random seed (overrides the scenario's)")
      ->type_name("UINT64");
  app.add_option("--reading,-r", run.reading,
                 "how the paper's numbers are read: effective (default), cgs or paper "
                 "(overrides the scenario's; docs/model.md)")
      ->check(CLI::IsMember(engine::reading_names()));
  app.add_option("--set", sets, "set a parameter before the start: --set slope_angle=40 (repeatable)")
      ->type_name("KEY=VALUE");
  app.add_option_function<int>(
         "--threads",
         [&sets](int threads) { sets.push_back("threads=" + std::to_string(threads)); },
         "threads of the step (default 0: every core from 10000 particles up, one below); "
         "every count gives the same results")
      ->type_name("INT")
      ->check(CLI::Range(0, engine::kMaxThreads));
  app.add_option("--frames", run.frame_interval,
                 "write extended-XYZ frames to frames.xyz every this much rain time")
      ->check(finite_positive());
  app.add_option("--frames-during-events", run.event_frame_interval,
                 "and, while an avalanche runs, a frame every this much dynamics time (the rain "
                 "clock stands still then)")
      ->check(finite_positive());
  app.add_flag("--vtk", run.vtk,
               "each frame also as VTK for ParaView: OUT/frames/*.vtp and OUT/frames.pvd");
  app.add_option("--from", run.initial_frames, "start from the last frame of an .xyz file")
      ->check(not_empty() & CLI::ExistingFile);
  app.add_option("--branch-at", request.branch_at,
                 "at this rain time fork the run into lanes A and B; B runs --branch there")
      ->check(finite_positive());
  app.add_option("--branch", request.branch_code,
                 "the Lua line lane B runs at --branch-at, e.g. 'rain(0)' (run: A and B write "
                 "OUT/A and OUT/B)")
      ->type_name("LUA");
  app.add_option("--quiet-stride", run.quiet_stride,
                 "timeseries row every this many steps without motion (1: every step)")
      ->check(positive_integer())
      ->capture_default_str();
}

// `rainslide animate RUN_FOLDER`: the options of app/animate.hpp's AnimateRequest.
CLI::App* add_animate_command(CLI::App& app, AnimateRequest& a) {
  CLI::App* animate = app.add_subcommand(
      "animate", "a run folder's frames.xyz as an animated GIF, drawn as the live map (docs/plots.md)");
  animate->add_option("dir", a.dir, "run folder (written with --frames and/or --frames-during-events)")
      ->required()
      ->check(CLI::ExistingDirectory);
  animate->add_option("--from", a.from, "first frame at this dynamics time [time] (default: the first)");
  animate->add_option("--to", a.to, "last frame at this dynamics time [time] (default: the last)");
  animate->add_option("--fps", a.fps, "GIF frames a second")->check(CLI::Range(1, 100))->capture_default_str();
  animate->add_option("--view", a.view, "what the map shows: state, water, ru (pore pressure) or fs "
                                        "(particle factor of safety)")
      ->check(CLI::IsMember({"state", "water", "ru", "fs"}))
      ->capture_default_str();
  animate->add_option("--format", a.format, "gif, or mp4 (needs ffmpeg)")
      ->check(CLI::IsMember({"gif", "mp4"}))
      ->capture_default_str();
  animate->add_option("--out,-o", a.out, "where to write (default DIR/plots)")->check(not_empty());
  animate->footer("Writes animation[_VIEW].dat + .gp + .gif; gnuplot animation.gp re-renders it,\n"
                  "gnuplot -e 'term=\"png\"' animation.gp writes one PNG a frame.");
  return animate;
}

void split_sets(const std::vector<std::string>& sets, RunOptions& run) {
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--set " + s + ": expected KEY=VALUE (e.g. --set slope_angle=40)");
    run.overrides.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
}

// --branch-at and --branch come together, and the line must compile.
void check_branch(const CliRequest& request) {
  const bool at = request.branch_at >= 0, code = !request.branch_code.empty();
  if (at != code)
    throw std::invalid_argument(at ? "--branch-at needs --branch CODE (the Lua line lane B runs)"
                                   : "--branch needs --branch-at T (when lane B forks)");
  if (!code) return;
  const std::string error = script::Scenario::syntax_error(request.branch_code, "--branch");
  if (!error.empty()) throw std::invalid_argument(escape_controls(error));
}

void parse_save_at(const std::vector<std::string>& args, CliRequest& request) {
  char* end = nullptr;
  const double t = std::strtod(args[0].c_str(), &end);
  if (args[0].empty() || *end != '\0' || !(t >= 0) || !std::isfinite(t))
    throw std::invalid_argument("--save-at " + args[0] + " " + args[1] +
                                ": T must be a finite time >= 0 on the rain clock");
  if (args[1].empty()) throw std::invalid_argument("--save-at: FILE must not be empty");
  request.save_at = t;
  request.save_file = args[1];
}

// A resumed run is the saved one: what would change its recipe is refused, not ignored.
void check_resume(const CLI::App& app, const CliRequest& request) {
  if (request.resume_file.empty()) return;
  for (const char* option : {"scenario", "--seed", "--set", "--reading", "--from"})
    if (app.count(option) > 0)
      throw std::invalid_argument(std::string("--resume takes the scenario and its options from ") +
                                  request.resume_file.string() + ": leave out " + option +
                                  " (--out, --until, --frames and --frames-during-events may be given)");
}

}  // namespace

std::string version_string() { return RAINSLIDE_VERSION; }

std::filesystem::path default_out_dir(const std::string& scenario) {
  return std::filesystem::path("runs") / std::filesystem::path(scenario).stem();
}

std::filesystem::path find_lua_dir() {
  if (const char* env = std::getenv("RAINSLIDE_LUA_DIR"); env && *env) return env;
  std::error_code ec;
  const auto exe = std::filesystem::canonical("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share" / "rainslide" / "lua";
    if (std::filesystem::is_directory(installed, ec)) return installed;
  }
  return std::filesystem::path(RAINSLIDE_SOURCE_DIR) / "lua";
}

bool parse_command_line(int argc, char** argv, CliRequest& request, int& exit_code) {
  CLI::App app{"rainslide " + version_string() +
               ": a particle model of rain-induced shallow landslides, for the classroom.\n"
               "Without a subcommand it opens the live view (headless summary when stdout is "
               "not a terminal)."};
  app.set_version_flag("--version", "rainslide " + version_string());
  std::vector<std::string> live_sets, run_sets;
  std::string live_seed, run_seed;
  add_run_options(app, request, live_sets, live_seed);

  CLI::App* run = app.add_subcommand("run", "run headless and write a run folder");
  CliRequest run_request;
  add_run_options(*run, run_request, run_sets, run_seed);
  run->add_flag("--plots", run_request.plots, "write plots into OUT/plots at the end");
  run->add_flag("--quiet,-q", run_request.quiet, "no progress bar and no summary");
  std::vector<std::string> save_at;
  run->add_option("--save-at", save_at,
                  "write a snapshot file when the rain clock reaches T (the run goes on); "
                  "--resume FILE continues from there")
      ->expected(2)
      ->type_name("T FILE");

  CLI::App* plot = app.add_subcommand("plot", "re-plot run folders (several: comparison plots)");
  plot->add_option("dirs", request.plot_dirs, "run folders")->required()->check(CLI::ExistingDirectory);
  plot->add_option("--label", request.plot_labels, "legend label per folder (repeatable)");
  plot->add_option("--out,-o", request.plot_out,
                   "where to write (default DIR/plots; several folders: FIRST/comparison)")
      ->check(not_empty());
  plot->add_flag("--log-energy", request.plot_log_energy,
                 "kinetic energy on a log axis (energy, compare_energy)");
  plot->add_option("--clock", request.plot_clock,
                   "time axis of the time series: dynamics (default, as the live strip chart) "
                   "or rain")
      ->check(CLI::IsMember({"dynamics", "rain"}))
      ->capture_default_str();
  plot->footer("Every plot is NAME.dat + NAME.gp (+ NAME.png when gnuplot is installed). For slides\n"
               "in another format: cd OUT && gnuplot -e 'term=\"svg\"' NAME.gp (or \"pdfcairo\");\n"
               "another clock or a log energy axis: gnuplot -e 'clock=\"rain\"; logy=1' energy.gp.");

  CLI::App* sweep = app.add_subcommand(
      "sweep", "run a scenario over a grid of parameter values and seeds (docs/sweeps.md)");
  SweepRequest& sw = request.sweep;
  sweep->add_option("scenario", sw.scenario, "preset or scenario file (.lua)");
  sweep->add_option("--vary", sw.vary,
                    "NAME=FROM:TO:STEP (TO included when on the grid) or NAME=v1,v2,... (repeatable)")
      ->type_name("SPEC");
  sweep->add_option("--seeds", sw.seeds, "seeds: 1..20, 1,4,9 or 7 (default 1)");
  sweep->add_option("--until,-t", sw.until, "horizon on the rain clock [time] (default: the scenario's)")
      ->check(finite_positive());
  sweep->add_option("--set", sw.sets, "a parameter for every point: --set slope_angle=40 (repeatable)")
      ->type_name("KEY=VALUE");
  sweep->add_option("--reading,-r", sw.reading, "how the paper's numbers are read (as for run)")
      ->check(CLI::IsMember(engine::reading_names()));
  sweep->add_option("--jobs,-j", sw.jobs, "runs at once (default: every core)")->check(positive_integer());
  sweep->add_option("--out,-o", sw.out_dir, "the sweep folder: runs/, logs/, sweep.csv, plots/")
      ->required()
      ->check(not_empty());
  sweep->add_flag("--emit", sw.emit,
                  "write the points as commands.txt (GNU Parallel) and slurm.sh (sbatch) instead");
  sweep->add_flag("--collect", sw.collect,
                  "build sweep.csv and the plots from the folders in --out; list the missing points");

  CLI::App* animate = add_animate_command(app, request.animate);

  app.add_subcommand("params", "list every parameter with its unit, default and meaning");
  app.require_subcommand(0, 1);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    exit_code = app.exit(error);
    if (exit_code != 0) exit_code = kExitUsage;
    return false;
  }
  try {
    if (run->parsed()) {
      run_request.mode = Mode::kRun;
      if (run->count("--seed") > 0) run_request.run.seed = parse_seed(run_seed);
      split_sets(run_sets, run_request.run);
      if (!save_at.empty()) parse_save_at(save_at, run_request);
      check_resume(*run, run_request);
      request = run_request;
    } else if (plot->parsed()) {
      request.mode = Mode::kPlot;
    } else if (sweep->parsed()) {
      request.mode = Mode::kSweep;
    } else if (animate->parsed()) {
      request.mode = Mode::kAnimate;
    } else if (app.got_subcommand("params")) {
      request.mode = Mode::kParams;
    } else {
      request.mode = Mode::kLive;
      if (app.count("--seed") > 0) request.run.seed = parse_seed(live_seed);
      split_sets(live_sets, request.run);
      check_resume(app, request);
    }
    check_branch(request);
  } catch (const std::invalid_argument& error) {
    std::cerr << "rainslide: " << error.what() << '\n';
    exit_code = kExitUsage;
    return false;
  }
  return true;
}

}  // namespace rainslide::app
