// Sweeps: the plan, the driver that runs its points as child processes, --emit and --collect.
#include "app/sweep.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <variant>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "app/cli.hpp"
#include "app/headless.hpp"
#include "app/terminal_text.hpp"
#include "engine/param_table.hpp"
#include "engine/params.hpp"
#include "export/folder_lock.hpp"
#include "export/json_integer.hpp"
#include "export/run_folder.hpp"
#include "export/run_writer.hpp"
#include "script/scenario.hpp"

extern char** environ;

namespace rainslide::app {
namespace {

using exporter::SweepPoint;
using Json = nlohmann::ordered_json;

volatile std::sig_atomic_t g_sweep_signal = 0;
extern "C" void rainslide_sweep_on_signal(int signal) { g_sweep_signal = signal; }

class SweepSignals {
 public:
  SweepSignals() {
    g_sweep_signal = 0;
    int_ = std::signal(SIGINT, rainslide_sweep_on_signal);
    term_ = std::signal(SIGTERM, rainslide_sweep_on_signal);
  }
  ~SweepSignals() {
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
  }
  SweepSignals(const SweepSignals&) = delete;
  SweepSignals& operator=(const SweepSignals&) = delete;

 private:
  void (*int_)(int) = nullptr;
  void (*term_)(int) = nullptr;
};

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

double parse_number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw std::invalid_argument(option + ": '" + text + "' is not a finite number");
  return v;
}

// A point's folder name: its values and seed, e.g. "slope_angle=35_seed=3".
std::string point_name(const std::vector<std::pair<std::string, std::string>>& values,
                       std::uint64_t seed) {
  std::string name;
  for (const auto& [k, v] : values) name += k + "=" + v + "_";
  return name + "seed=" + std::to_string(seed);
}

Json plan_json(const SweepPlan& plan) {
  Json j;
  j["schema"] = 1;
  j["scenario"] = plan.scenario;
  j["until"] = plan.until;
  j["sets"] = plan.sets;
  j["reading"] = plan.reading;
  j["sweep_file"] = plan.sweep_file;
  Json axes = Json::array();
  for (const auto& a : plan.axes) axes.push_back({{"name", a.name}, {"values", a.values}});
  j["vary"] = axes;
  j["seeds"] = plan.seeds;
  Json points = Json::array();
  for (const auto& p : plan.points) {
    Json values = Json::object();
    for (const auto& [k, v] : p.values) values[k] = v;
    points.push_back({{"name", p.name}, {"values", values}, {"seed", p.seed}});
  }
  j["points"] = points;
  return j;
}

SweepPlan plan_from_json(const Json& j, const std::filesystem::path& file) {
  SweepPlan plan;
  try {
    const auto schema = exporter::json_integer<int>(j.at("schema"));
    if (schema != 1)
      throw std::invalid_argument(file.string() + ": sweep plan schema " + std::to_string(schema) +
                                  ", this build reads 1");
    plan.scenario = j.at("scenario").get<std::string>();
    plan.until = j.at("until").get<double>();
    plan.sets = j.at("sets").get<std::vector<std::string>>();
    plan.reading = j.at("reading").get<std::string>();
    plan.sweep_file = j.value("sweep_file", std::string());
    for (const auto& a : j.at("vary")) plan.axes.push_back({a.at("name"), a.at("values")});
    for (const auto& s : j.at("seeds")) plan.seeds.push_back(exporter::json_integer<std::uint64_t>(s));
    for (const auto& p : j.at("points")) {
      SweepPoint point;
      point.name = p.at("name").get<std::string>();
      point.seed = exporter::json_integer<std::uint64_t>(p.at("seed"));
      for (const auto& a : plan.axes) point.values.emplace_back(a.name, p.at("values").at(a.name).get<std::string>());
      plan.points.push_back(std::move(point));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(file.string() + ": not a sweep plan (" + e.what() + ")");
  } catch (const std::runtime_error& e) {  // json_integer: a seed or schema out of range
    throw std::invalid_argument(file.string() + ": not a sweep plan (" + e.what() + ")");
  }
  return plan;
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(file.string() + ": cannot write");
  }
  std::filesystem::rename(temporary, file);
}

int exit_code_of(const std::string& status) {
  if (status == "completed") return kExitOk;
  if (status == "interrupted") return kExitInterrupted;
  if (status == "script_error") return kExitScriptError;
  if (status == "numerical_error") return kExitNumerical;
  return kExitFailure;
}

// What a sweep file's summary(run) sees of a run folder.
script::RunDigest digest(const exporter::RunData& data, const exporter::RunFigures& figures) {
  script::RunDigest d;
  for (const auto& name : exporter::figure_names()) d.figures.emplace_back(name, exporter::figure(figures, name));
  if (data.info)
    for (const auto& [name, value] : data.info->params)
      if (const auto* number = std::get_if<engine::Real>(&value)) d.params.emplace_back(name, *number);
  if (!data.timeseries.empty()) {
    const auto& r = data.timeseries.back();
    d.final = {{"t", r.rain_time},           {"dynamics_time", r.dynamics_time},
               {"kinetic_energy", r.kinetic_energy}, {"moving", r.moving},
               {"triggered", static_cast<double>(r.triggered)}, {"left", r.left},
               {"on_slope", r.on_slope},    {"total_water", r.total_water},
               {"runoff", r.runoff},        {"mean_saturation", r.mean_saturation},
               {"mean_pore_pressure_ratio", r.mean_pore_pressure_ratio},
               {"min_factor_of_safety", r.min_factor_of_safety}};
  }
  d.events = data.events;
  d.triggers = data.triggers;
  for (const auto& p : data.particles) {
    d.x.push_back(p.x);
    d.y.push_back(p.y);
    d.x0.push_back(p.x0);
    d.y0.push_back(p.y0);
  }
  return d;
}

// The sweep file of a plan, loaded for its summary(run) (none: nullptr).
std::unique_ptr<script::Scenario> load_summary(const SweepPlan& plan, const std::filesystem::path& lua_dir) {
  if (plan.sweep_file.empty()) return nullptr;
  script::ScenarioOptions options;
  options.lua_dir = lua_dir;
  auto file = script::Scenario::load(plan.sweep_file, options);
  if (!file->sweep_spec() || !file->sweep_spec()->has_summary) return nullptr;
  return file;
}

// The point's outcome from its folder: "completed" only when run.json (written last, renamed
// into place) says so; "missing" when the folder or its run.json is absent; "incomplete" for a
// run.json that still says "running" (the run was killed).
void read_point(const std::filesystem::path& dir, SweepPoint& point,
                script::Scenario* summary = nullptr) {
  const auto folder = dir / "runs" / point.name;
  point.status = "missing";
  point.exit_code = -1;
  point.reason.clear();
  point.figures = {};
  std::ifstream in(folder / "run.json");
  if (!in) return;
  Json j;
  try {
    in >> j;
  } catch (const std::exception&) {
    point.status = "incomplete";
    point.reason = "run.json does not parse";
    return;
  }
  point.status = j.value("status", std::string("incomplete"));
  if (point.status == "running") {
    point.status = "incomplete";
    point.reason = "the run did not finish (killed?)";
    return;
  }
  point.exit_code = exit_code_of(point.status);
  point.reason = j.value("message", std::string());
  try {
    const exporter::RunData data = exporter::read_run_folder(folder);
    point.figures = exporter::run_figures(data);
    if (summary && point.status == "completed") point.extra = summary->summarize(digest(data, point.figures));
  } catch (const std::exception& e) {
    point.reason += (point.reason.empty() ? "" : "; ") + std::string(e.what());
  }
}

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else if (s >= 60) std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(text, sizeof text, "%lds", s);
  return text;
}

// sweep.csv and plots/ from every point's folder; returns the points as read.
std::vector<SweepPoint> summarize(const std::filesystem::path& dir, const SweepPlan& plan,
                      const std::filesystem::path& lua_dir, std::ostream& out) {
  std::vector<SweepPoint> points = plan.points;
  std::size_t missing = 0, failed = 0;
  const std::unique_ptr<script::Scenario> summary = load_summary(plan, lua_dir);
  for (auto& p : points) {
    read_point(dir, p, summary.get());
    missing += p.status == "missing" || p.status == "incomplete";
    failed += p.exit_code > 0;
  }
  std::vector<std::string> varied;
  for (const auto& a : plan.axes) varied.push_back(a.name);
  exporter::write_sweep_csv(dir / "sweep.csv", varied, points);
  out << "sweep.csv: " << points.size() << " points, " << points.size() - missing - failed
      << " completed, " << failed << " failed, " << missing << " missing\n";
  if (!varied.empty()) {
    exporter::PlotOptions options;
    options.out_dir = dir / "plots";
    try {
      const exporter::PlotReport report = exporter::write_sweep_plots(varied, points, options);
      out << "plots: " << report.written.size() << " files in " << options.out_dir.string() << '\n';
      for (const auto& note : report.notes) out << "note: " << note << '\n';
    } catch (const std::exception& e) {
      out << "plots failed: " << e.what() << '\n';
    }
  }
  return points;
}

// A point run here next to jobs - 1 others: one thread each (the cores are the jobs'), unless
// the sweep sets threads itself. Threads change no bit, so the results are those of
// point_command.
std::vector<std::string> local_command(const SweepPlan& plan, const SweepPoint& point,
                                       const std::filesystem::path& dir, std::size_t jobs) {
  std::vector<std::string> c = point_command(plan, point, dir);
  const auto sets_threads = [](const std::string& s) { return s.rfind("threads=", 0) == 0; };
  const bool chosen = std::any_of(plan.sets.begin(), plan.sets.end(), sets_threads) ||
                      std::any_of(point.values.begin(), point.values.end(),
                                  [](const auto& kv) { return kv.first == "threads"; });
  if (jobs > 1 && !chosen) c.insert(c.end(), {"--threads", "1"});
  return c;
}

// One child: `rainslide run ...` in a process group of its own (the driver forwards signals
// once), stdout and stderr into logs/<point>.txt.
pid_t spawn(const std::vector<std::string>& command, const std::filesystem::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setpgroup(&attributes, 0);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  std::vector<char*> argv;
  for (const auto& word : command) argv.push_back(const_cast<char*>(word.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) throw std::runtime_error(command[0] + ": cannot start (" + std::strerror(error) + ")");
  return pid;
}

int run_local(const SweepRequest& request, const SweepPlan& plan, std::ostream& out,
              std::ostream& err) {
  const auto& dir = request.out_dir;
  std::filesystem::create_directories(dir / "runs");
  std::filesystem::create_directories(dir / "logs");
  const exporter::FolderLock lock(dir);  // a second sweep into dir is refused here
  const Json planned = plan_json(plan);
  const auto plan_file = dir / "sweep.json";
  if (std::filesystem::exists(plan_file)) {
    std::ifstream in(plan_file);
    Json before;
    try {
      in >> before;
    } catch (const std::exception&) {
      before = Json();
    }
    if (before != planned)
      throw std::invalid_argument(dir.string() + " holds another sweep (its sweep.json plans other points); "
                                  "use another --out, or --collect it");
  }
  write_text(plan_file, planned.dump(2) + "\n");

  std::vector<std::size_t> todo;
  std::size_t skipped = 0;
  for (std::size_t k = 0; k < plan.points.size(); ++k) {
    SweepPoint p = plan.points[k];
    read_point(dir, p);
    if (p.status == "completed") ++skipped;
    else todo.push_back(k);
  }
  if (skipped > 0) out << skipped << " of " << plan.points.size() << " points already complete: skipped\n";
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs = request.jobs > 0 ? static_cast<std::size_t>(request.jobs) : cores;
  const bool bar = isatty(STDERR_FILENO);
  const SweepSignals signals;
  struct Running {
    pid_t pid;
    std::size_t point;
    std::chrono::steady_clock::time_point started;
  };
  std::vector<Running> running;
  std::size_t next = 0, done = 0, failed = 0;
  double busy_seconds = 0;
  bool forwarded = false;
  const auto start = std::chrono::steady_clock::now();
  auto last_draw = start - std::chrono::seconds(1);
  const auto draw = [&](bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!bar || (!force && now - last_draw < std::chrono::milliseconds(200))) return;
    last_draw = now;
    const std::size_t total = todo.size();
    const double per_point = done > 0 ? busy_seconds / static_cast<double>(done) : NAN;
    const double eta = per_point * static_cast<double>(total - done) / static_cast<double>(jobs);
    constexpr int kWidth = 24;
    const int filled = total > 0 ? static_cast<int>(kWidth * done / total) : kWidth;
    err << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
        << std::string(static_cast<std::size_t>(kWidth - filled), ' ') << "] " << done << "/" << total
        << " done, " << running.size() << " running, " << failed << " failed, ETA "
        << duration_text(eta) << "   " << std::flush;
  };
  while ((!g_sweep_signal && next < todo.size()) || !running.empty()) {
    if (g_sweep_signal && !forwarded) {
      forwarded = true;
      for (const auto& r : running) kill(r.pid, g_sweep_signal == SIGTERM ? SIGTERM : SIGINT);
    }
    while (!g_sweep_signal && next < todo.size() && running.size() < jobs) {
      const SweepPoint& p = plan.points[todo[next]];
      std::error_code ec;
      std::filesystem::remove_all(dir / "runs" / p.name, ec);  // an unfinished earlier attempt
      running.push_back({spawn(local_command(plan, p, dir, jobs), dir / "logs" / (p.name + ".txt")),
                         todo[next], std::chrono::steady_clock::now()});
      ++next;
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t r = waitpid(it->pid, &status, WNOHANG);
      if (r == 0) {
        ++it;
        continue;
      }
      reaped = true;
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->started).count();
      SweepPoint p = plan.points[it->point];
      read_point(dir, p);
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      if (p.status != "completed" && !(g_sweep_signal && code == kExitInterrupted)) ++failed;
      if (p.status == "completed" || !g_sweep_signal) {
        ++done;
        busy_seconds += seconds;
      }
      if (!bar || p.status != "completed") {
        if (bar) err << '\r' << std::string(100, ' ') << '\r';
        (p.status == "completed" ? out : err)
            << "point " << p.name << ": " << (p.status == "completed" ? "completed" : "failed")
            << " (exit " << code << ", " << duration_text(seconds) << ")"
            << (p.status == "completed" ? "" : "; see " + (dir / "logs" / (p.name + ".txt")).string())
            << '\n';
      }
      it = running.erase(it);
    }
    draw(reaped);
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(5));  // a point's end
                                                                             // starts the next soon
  }
  if (bar) err << '\r' << std::string(100, ' ') << '\r' << std::flush;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << "ran " << done << " points in " << duration_text(wall) << " with " << jobs << " job"
      << (jobs == 1 ? "" : "s") << "\n";
  const auto summary_start = std::chrono::steady_clock::now();
  summarize(dir, plan, request.lua_dir, out);
  out << "summary and plots in "
      << std::chrono::duration<double>(std::chrono::steady_clock::now() - summary_start).count() << " s\n";
  if (g_sweep_signal) {
    err << "interrupted: the points in flight will run again; the same command goes on from here\n";
    return kExitInterrupted;
  }
  return failed > 0 ? kExitFailure : kExitOk;
}

int emit(const SweepRequest& request, const SweepPlan& plan, std::ostream& out) {
  const auto& dir = request.out_dir;
  std::filesystem::create_directories(dir / "runs");
  std::filesystem::create_directories(dir / "logs");
  const auto absolute = std::filesystem::absolute(dir);
  std::string commands;
  for (const auto& p : plan.points) {
    std::string line;
    for (const auto& word : point_command(plan, p, absolute)) {
      if (!line.empty()) line += ' ';
      line += shell_quote(word);
    }
    commands += line + "\n";
  }
  write_text(dir / "commands.txt", commands);
  write_text(dir / "sweep.json", plan_json(plan).dump(2) + "\n");
  const std::string list = shell_quote((absolute / "commands.txt").string());
  std::ostringstream slurm;
  slurm << "#!/bin/bash\n"
        << "# A Slurm job array over the sweep's points, one task per line of commands.txt:\n"
        << "#   sbatch " << (absolute / "slurm.sh").string() << "\n"
        << "# then, anywhere the folders are visible: rainslide sweep --collect " << absolute.string() << "\n"
        << "#SBATCH --job-name=rainslide-sweep\n"
        << "#SBATCH --array=1-" << plan.points.size() << "\n"
        << "#SBATCH --ntasks=1\n"
        << "#SBATCH --cpus-per-task=1\n"
        << "#SBATCH --output=" << (absolute / "logs" / "slurm-%A_%a.txt").string() << "\n"
        << "set -eu\n"
        << "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << list << ")\n"
        << "[ -n \"$line\" ] || { echo \"no point $SLURM_ARRAY_TASK_ID in commands.txt\" >&2; exit 2; }\n"
        << "eval \"$line\"\n";
  write_text(dir / "slurm.sh", slurm.str());
  std::filesystem::permissions(dir / "slurm.sh", std::filesystem::perms::owner_exec,
                               std::filesystem::perm_options::add);
  out << plan.points.size() << " points in " << (dir / "commands.txt").string() << "\n"
      << "  locally:        parallel --jobs " << std::max(1u, std::thread::hardware_concurrency())
      << " < " << list << "\n"
      << "  over SSH hosts: parallel --sshloginfile HOSTS < " << list << "\n"
      << "  Slurm:          sbatch " << shell_quote((absolute / "slurm.sh").string()) << "\n"
      << "then: rainslide sweep --collect " << shell_quote(absolute.string()) << "\n";
  return kExitOk;
}

int collect(const SweepRequest& request, std::ostream& out, std::ostream& err) {
  const auto file = request.out_dir / "sweep.json";
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": no sweep plan here (run `rainslide sweep ... --out DIR` or --emit first)");
  Json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw std::invalid_argument(file.string() + ": " + e.what());
  }
  const SweepPlan plan = plan_from_json(j, file);
  const exporter::FolderLock lock(request.out_dir);
  std::string names;
  std::size_t missing = 0;
  for (const auto& p : summarize(request.out_dir, plan, request.lua_dir, out)) {
    if (p.status != "missing" && p.status != "incomplete") continue;
    if (missing++ < 20) names += (names.empty() ? "" : ", ") + p.name;
  }
  if (missing == 0) return kExitOk;
  err << missing << " point" << (missing == 1 ? "" : "s") << " still missing: " << names
      << (missing > 20 ? ", ..." : "") << "\n";
  return kExitFailure;
}

}  // namespace

std::string shell_quote(const std::string& text) {
  if (!text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_-.,/=:+@%") == std::string::npos)
    return text;
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

SweepAxis parse_axis(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw std::invalid_argument("--vary " + spec + ": expected NAME=FROM:TO:STEP or NAME=v1,v2,...");
  SweepAxis axis{spec.substr(0, eq), {}};
  const std::string values = spec.substr(eq + 1);
  const std::string option = "--vary " + spec;
  if (values.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream in(values);
    for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
    if (parts.size() != 3) throw std::invalid_argument(option + ": expected FROM:TO:STEP");
    const double from = parse_number(option, parts[0]), to = parse_number(option, parts[1]),
                 step = parse_number(option, parts[2]);
    if (!(step > 0)) throw std::invalid_argument(option + ": STEP must be > 0");
    if (to < from) throw std::invalid_argument(option + ": TO must not be below FROM");
    const double count = std::floor((to - from) / step + 1e-9) + 1;
    if (count > 100000) throw std::invalid_argument(option + ": more than 100000 values");
    for (long k = 0; k < static_cast<long>(count); ++k) axis.values.push_back(number_text(from + static_cast<double>(k) * step));
  } else {
    std::stringstream in(values);
    for (std::string value; std::getline(in, value, ',');) {
      if (value.empty()) throw std::invalid_argument(option + ": an empty value");
      axis.values.push_back(value);
    }
  }
  return axis;
}

std::vector<std::uint64_t> parse_seeds(const std::string& spec) {
  const auto whole = [&](const std::string& text) {
    std::size_t used = 0;
    unsigned long long v = 0;
    try {
      if (!text.empty() && text[0] != '-') v = std::stoull(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (text.empty() || used != text.size())
      throw std::invalid_argument("--seeds " + spec + ": '" + text + "' is not a whole number >= 0");
    return static_cast<std::uint64_t>(v);
  };
  std::vector<std::uint64_t> seeds;
  if (const auto dots = spec.find(".."); dots != std::string::npos) {
    const std::uint64_t a = whole(spec.substr(0, dots)), b = whole(spec.substr(dots + 2));
    if (b < a) throw std::invalid_argument("--seeds " + spec + ": the last seed is below the first");
    if (b - a >= 100000) throw std::invalid_argument("--seeds " + spec + ": more than 100000 seeds");
    for (std::uint64_t s = a; s <= b; ++s) seeds.push_back(s);
  } else {
    std::stringstream in(spec);
    for (std::string s; std::getline(in, s, ',');) seeds.push_back(whole(s));
  }
  if (seeds.empty()) throw std::invalid_argument("--seeds: no seed given");
  return seeds;
}

SweepPlan make_plan(const SweepRequest& request) {
  SweepPlan plan;
  std::error_code ec;
  plan.binary = std::filesystem::canonical("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's path (/proc/self/exe)");
  plan.scenario = request.scenario;
  if (plan.scenario.size() > 4 && plan.scenario.substr(plan.scenario.size() - 4) == ".lua") {
    if (!std::filesystem::is_regular_file(plan.scenario))
      throw std::invalid_argument(plan.scenario + ": no such scenario file");
    plan.scenario = std::filesystem::canonical(plan.scenario).string();
  } else {
    engine::preset(plan.scenario);  // throws for an unknown preset, listing the known ones
  }
  plan.until = request.until;
  plan.sets = request.sets;
  plan.reading = request.reading;
  for (const auto& spec : request.vary) {
    SweepAxis axis = parse_axis(spec);
    for (const auto& other : plan.axes)
      if (other.name == axis.name) throw std::invalid_argument("--vary " + axis.name + " given twice");
    plan.axes.push_back(std::move(axis));
  }
  plan.seeds = parse_seeds(request.seeds.empty() ? "1" : request.seeds);
  // The product, each combination checked as the run will check it.
  std::vector<std::size_t> index(plan.axes.size(), 0);
  std::size_t total = plan.seeds.size();
  for (const auto& a : plan.axes) total *= a.values.size();
  if (total > 100000) throw std::invalid_argument("a sweep of " + std::to_string(total) + " points: at most 100000");
  for (;;) {
    std::vector<std::pair<std::string, std::string>> values;
    engine::Params params;
    for (const auto& s : plan.sets) {
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set " + s + ": expected KEY=VALUE");
      engine::set_param_from_string(params, s.substr(0, eq), s.substr(eq + 1));
    }
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      values.emplace_back(plan.axes[a].name, plan.axes[a].values[index[a]]);
      try {
        engine::set_param_from_string(params, plan.axes[a].name, plan.axes[a].values[index[a]]);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("--vary " + plan.axes[a].name + ": " + e.what());
      }
    }
    try {
      engine::validate(params);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("point " + point_name(values, plan.seeds.front()) + ": " + e.what());
    }
    for (const std::uint64_t seed : plan.seeds) {
      SweepPoint point;
      point.name = point_name(values, seed);
      point.values = values;
      point.seed = seed;
      plan.points.push_back(std::move(point));
    }
    std::size_t a = plan.axes.size();
    while (a > 0 && ++index[a - 1] == plan.axes[a - 1].values.size()) index[--a] = 0;
    if (a == 0) break;
  }
  return plan;
}

std::vector<std::string> point_command(const SweepPlan& plan, const SweepPoint& point,
                                       const std::filesystem::path& dir) {
  std::vector<std::string> c{plan.binary.string(), "run", plan.scenario};
  if (plan.until > 0) c.insert(c.end(), {"--until", number_text(plan.until)});
  if (!plan.reading.empty()) c.insert(c.end(), {"--reading", plan.reading});
  for (const auto& s : plan.sets) c.insert(c.end(), {"--set", s});
  for (const auto& [k, v] : point.values) c.insert(c.end(), {"--set", k + "=" + v});
  c.insert(c.end(), {"--seed", std::to_string(point.seed), "--out", (dir / "runs" / point.name).string(), "-q"});
  return c;
}

SweepRequest with_sweep_file(SweepRequest request, std::string& sweep_file) {
  sweep_file.clear();
  const std::string& s = request.scenario;
  if (s.size() <= 4 || s.substr(s.size() - 4) != ".lua" || !std::filesystem::is_regular_file(s)) return request;
  script::ScenarioOptions options;
  options.lua_dir = request.lua_dir;
  const auto file = script::Scenario::load(s, options);
  if (!file->sweep_spec()) return request;  // a scenario
  const script::SweepSpec& spec = *file->sweep_spec();
  sweep_file = std::filesystem::canonical(s).string();
  std::string scenario = spec.scenario;
  if (scenario.size() > 4 && scenario.substr(scenario.size() - 4) == ".lua" &&
      std::filesystem::path(scenario).is_relative())
    scenario = (std::filesystem::path(sweep_file).parent_path() / scenario).string();
  request.scenario = scenario;
  std::vector<std::string> vary = spec.vary;
  vary.insert(vary.end(), request.vary.begin(), request.vary.end());
  request.vary = vary;
  if (request.seeds.empty()) request.seeds = spec.seeds;
  if (request.until <= 0) request.until = spec.horizon;
  if (request.reading.empty()) request.reading = spec.reading;
  std::vector<std::string> sets = spec.sets;
  sets.insert(sets.end(), request.sets.begin(), request.sets.end());
  request.sets = sets;
  return request;
}

int run_sweep_command(const SweepRequest& given, std::ostream& out, std::ostream& err) {
  try {
    if (given.out_dir.empty()) throw std::invalid_argument("sweep: --out DIR is required");
    if (given.collect) return collect(given, out, err);
    if (given.scenario.empty()) throw std::invalid_argument("sweep: a scenario is required (a preset or a .lua file)");
    std::string sweep_file;
    const SweepRequest request = with_sweep_file(given, sweep_file);
    SweepPlan plan = make_plan(request);
    plan.sweep_file = sweep_file;
    if (request.emit) return emit(request, plan, out);
    return run_local(request, plan, out, err);
  } catch (const script::ScriptError& e) {
    err << "rainslide sweep: " << escape_controls(e.what()) << '\n';
    return kExitScriptError;
  } catch (const std::invalid_argument& e) {
    err << "rainslide sweep: " << escape_controls(e.what()) << '\n';
    return kExitUsage;
  } catch (const exporter::OutputError& e) {
    err << "rainslide sweep: " << escape_controls(e.what()) << '\n';
    return kExitOutput;
  } catch (const std::exception& e) {
    err << "rainslide sweep: " << escape_controls(e.what()) << '\n';
    return kExitOutput;
  }
}

}  // namespace rainslide::app
