// The runner loop shared by the live view and the headless mode.
#include "app/runner.hpp"

#include "app/session.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <sstream>

#include "engine/units.hpp"
#include "export/plots.hpp"
#include "export/run_folder.hpp"
#include "export/run_writer.hpp"
#include "export/xyz.hpp"
#include "script/scenario.hpp"
#include "tui/views.hpp"

namespace rainslide::app {
namespace {

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool is_script_path(const std::string& scenario) {
  return scenario.size() > 4 && scenario.substr(scenario.size() - 4) == ".lua";
}

// A preset runs as a built-in scenario, so the ':' line and the schedule work the same way.
std::string preset_script(const std::string& name) {
  engine::preset(name);  // throws for an unknown name, listing the known ones
  std::ostringstream code;
  const double stop = engine::preset_rain_stop_time(name);
  code << "scenario { name = \"" << name << "\", preset = \"" << name << "\", horizon = "
       << (stop >= 0 ? 300 : 3000) << " }\n";
  if (stop >= 0)
    code << "at(" << stop << ", function() rain(0); say(\"rain stopped at t = %.2f\", clock.rain) end)\n";
  return code.str();
}

// "[t = 12.5] error: text", continuation lines (tracebacks) indented.
void write_log_line(std::ostream& out, const LogLine& line) {
  out << "[t = " << line.rain_time << "] " << tui::kind_name(line.kind) << ": ";
  for (const char c : line.text) {
    out << c;
    if (c == '\n') out << "    ";
  }
  out << '\n';
}

}  // namespace

const char* status_name(RunStatus status) {
  switch (status) {
    case RunStatus::kRunning: return "running";
    case RunStatus::kCompleted: return "completed";
    case RunStatus::kInterrupted: return "interrupted";
    case RunStatus::kScriptError: return "script_error";
    case RunStatus::kNumericalError: return "numerical_error";
  }
  return "unknown";
}

namespace {

// The scenario of a run and its parameters after the overrides, validated.
std::unique_ptr<script::Scenario> load_scenario(const RunOptions& options, engine::Params& params) {
  script::ScenarioOptions script_options;
  script_options.lua_dir = options.lua_dir;
  script_options.seed = options.seed;
  script_options.reading = options.reading;
  script_options.disable_failing_callbacks = options.script_errors_pause;
  script_options.interrupt_requested = options.interrupt_requested;
  std::unique_ptr<script::Scenario> scenario =
      options.scenario_source
          ? script::Scenario::load_string(*options.scenario_source, options.scenario, script_options)
      : is_script_path(options.scenario)
          ? script::Scenario::load(options.scenario, script_options)
          : script::Scenario::load_string(preset_script(options.scenario),
                                          "(preset " + options.scenario + ")", script_options);
  params = scenario->params();
  for (const auto& [key, value] : options.overrides) engine::set_param_from_string(params, key, value);
  if (options.seed) params.seed = *options.seed;
  engine::validate(params);
  return scenario;
}

}  // namespace

void Runner::check(const RunOptions& options) {
  engine::Params params;
  load_scenario(open_session(options), params);
}

Runner::Runner(RunOptions options) : Runner(std::move(options), false) {}

Runner::Runner(RunOptions options, bool replaying)
    : options_(open_session(std::move(options))), start_ns_(now_ns()), replaying_(replaying) {
  engine::Params params;
  scenario_ = load_scenario(options_, params);
  scenario_text_ = options_.scenario_source;
  if (!scenario_text_ && is_script_path(options_.scenario)) {  // as loaded: session.lua embeds it
    std::ifstream in(options_.scenario, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    scenario_text_ = text.str();
  }
  scenario_name_ = scenario_->name();
  reading_ = scenario_->reading();
  until_ = options_.until > 0 ? options_.until : scenario_->until();
  dynamics_limit_ = options_.dynamics_limit > 0 ? options_.dynamics_limit : 10 * until_ + 1000;
  std::vector<std::string> frame_warnings;  // logged once the log exists
  if (!options_.initial_frames.empty())
    simulation_ = std::make_unique<engine::Simulation>(
        params, exporter::read_start_frame(options_.initial_frames, params, &frame_warnings));
  else
    simulation_ = std::make_unique<engine::Simulation>(params);
  if (!options_.out_dir.empty()) {
    exporter::RunWriterConfig info{options_.scenario, options_.version,       until_,
                                   options_.quiet_stride, options_.frame_interval, reading_,
                                   options_.event_frame_interval, options_.vtk};
    if (info.vtk && !(info.frame_interval > 0) && !(info.event_frame_interval > 0))
      throw std::invalid_argument("--vtk writes the frames as VTK too: give --frames T and/or "
                                  "--frames-during-events DT");
    writer_ = std::make_unique<exporter::RunWriter>(options_.out_dir, info, *simulation_);
    log_file_.open(options_.out_dir / "log.txt");
  }
  for (auto& warning : frame_warnings) log(LogLine::Kind::kWarning, std::move(warning));
  try {
    scenario_->attach(*simulation_);
  } catch (const script::ScriptError& error) {
    script_error(error);
  } catch (const script::Interrupted& interruption) {  // a signal in on_start: as between steps
    log(LogLine::Kind::kWarning, interruption.what());
    finish(RunStatus::kInterrupted);
  }
  start_branch_calls_ = scenario_->branch_calls();
  if (!replaying_) write_session();
}

Runner::~Runner() {
  if (status_ == RunStatus::kRunning) finish(RunStatus::kInterrupted);
  if (export_job_.valid()) export_job_.wait();  // the plots finish before the folder is let go
}

void Runner::log(LogLine::Kind kind, std::string text) {
  // A replay repeats what the screen showed before: log.txt keeps it, the view does not.
  if (replaying_ && kind != LogLine::Kind::kDetail) {
    kind = LogLine::Kind::kDetail;
    text = "(replay) " + text;
  }
  LogLine line{kind, simulation_ ? simulation_->observables().rain_time : 0, std::move(text)};
  // say() text beyond kSaidKept is counted, not kept: a script that says in a loop cannot
  // fill the disk (400 MB in 3 s). The rest of the log is kept whole.
  const bool said = kind == LogLine::Kind::kScript;
  if (said && said_bytes_ + line.text.size() > kSaidKept) {
    if (said_dropped_ == 0 && log_file_.is_open())
      write_log_line(log_file_, {LogLine::Kind::kWarning, line.rain_time,
                                 "say() text beyond 64 MiB is not kept in log.txt (the lines after "
                                 "this one are those of the app)"});
    said_dropped_ += line.text.size() + 1;
  } else if (log_file_.is_open()) {
    said_bytes_ += said ? line.text.size() + 1 : 0;
    write_log_line(log_file_, line);
    log_file_.flush();  // an interrupted or crashed run keeps its log
  }
  log_.push(std::move(line));
}

void Runner::log_script_error(const script::ScriptError& error) {
  ++script_errors_;
  if (first_error_.empty()) first_error_ = error.what();
  // The traceback first and the message last (as Python prints them), so that the newest line
  // of a short log pane is the message. Frames of C code without a name say nothing.
  std::string traceback;
  std::istringstream lines(error.traceback());
  for (std::string line; std::getline(lines, line);)
    if (line != "\t[C]: in ?") traceback += (traceback.empty() ? "" : "\n") + line;
  if (traceback.find('\n') != std::string::npos) log(LogLine::Kind::kError, traceback);
  log(LogLine::Kind::kError, error.what());
}

void Runner::script_error(const script::ScriptError& error) {
  log_script_error(error);
  if (!options_.script_errors_pause) {
    finish(RunStatus::kScriptError);
    return;
  }
  pause_request_ = PauseRequest::kScriptError;
  log(LogLine::Kind::kWarning,
      "paused; the callback is disabled (:callbacks() lists it). Space resumes the rest.");
}

std::string Runner::run_message() const {
  if (status_ == RunStatus::kScriptError || script_errors_ == 0) return first_error_;
  // The run went on after pausing: not a failed run, but the errors are on record.
  return std::to_string(script_errors_) + " script error" + (script_errors_ == 1 ? "" : "s") +
         " (the run paused and went on); the first: " + first_error_;
}

double Runner::wall_seconds() const { return static_cast<double>(now_ns() - start_ns_) * 1e-9; }

PauseRequest Runner::take_pause_request() {
  const PauseRequest request = pause_request_;
  pause_request_ = PauseRequest::kNone;
  return request;
}

void Runner::note_events() {
  const auto& events = simulation_->events();
  const engine::Units units = simulation_->params().units;
  const auto number = [](double v) { return tui::format_number(v); };
  if (events.size() > events_noted_ && !event_start_noted_) {
    const auto& e = events.back();
    std::ostringstream m;
    m << "event " << e.id << " starts: particle " << e.first_particle << " at x " << number(e.first_x)
      << ", y " << number(e.first_y) << " " << engine::unit_label(units, "length");
    log(LogLine::Kind::kEvent, m.str());
    event_start_noted_ = true;
  }
  if (events.size() > events_noted_ && !events.back().ongoing()) {
    const auto& e = events.back();
    std::ostringstream m;
    m << "event " << e.id << " ends: " << e.particles << (e.particles == 1 ? " particle, " : " particles, ")
      << e.left << " left the slope, peak KE " << number(e.peak_kinetic_energy) << " "
      << engine::unit_label(units, "energy");
    log(LogLine::Kind::kEvent, m.str());
    events_noted_ = events.size();
    event_start_noted_ = false;
  }
  const auto& hits = simulation_->hits();
  for (; hits_noted_ < hits.size(); ++hits_noted_) {
    const engine::HitRecord& h = hits[hits_noted_];
    log(LogLine::Kind::kEvent,
        "event " + std::to_string(h.event) + " reaches " +
            simulation_->interventions().assets[static_cast<std::size_t>(h.asset)].name);
  }
}

// One line per asset: which avalanches reached it, with how many particles and what energy.
std::vector<std::string> assets_summary(const engine::Simulation& sim) {
  std::vector<std::string> lines;
  const auto& assets = sim.interventions().assets;
  const auto number = [](double v) { return tui::format_number(v); };
  const std::string energy = engine::unit_label(sim.params().units, "energy");
  for (std::size_t a = 0; a < assets.size(); ++a) {
    std::ostringstream m;
    m << assets[a].name << ": ";
    int hits = 0;
    for (const engine::HitRecord& h : sim.hits()) {
      if (h.asset != static_cast<int>(a)) continue;
      const engine::EventRecord& e = sim.events()[static_cast<std::size_t>(h.event)];
      m << (hits++ == 0 ? "hit by event " : ", event ") << h.event << " (" << h.particles
        << (h.particles == 1 ? " particle, " : " particles, ") << "KE " << number(h.kinetic_energy)
        << " " << energy << " on arrival, the event's peak " << number(e.peak_kinetic_energy)
        << ")";
    }
    if (hits == 0) m << "not hit";
    lines.push_back(m.str());
  }
  return lines;
}

void Runner::handle(const script::StepRequests& requests) {
  // Messages and errors in the order they happened.
  std::size_t said = 0;
  for (const auto& failure : requests.errors) {
    for (; said < failure.after_messages && said < requests.messages.size(); ++said)
      log(LogLine::Kind::kScript, requests.messages[said]);
    script_error(failure.error);
  }
  for (; said < requests.messages.size(); ++said) log(LogLine::Kind::kScript, requests.messages[said]);
  if (replaying_) {  // it all happened before the rewind; only stop() changes the run
    if (requests.stop) finish(RunStatus::kCompleted);
    return;
  }
  if (requests.pause && pause_request_ == PauseRequest::kNone) pause_request_ = PauseRequest::kScript;
  if (requests.fork > 0 && requests.fork <= start_branch_calls_) {
    log(LogLine::Kind::kWarning, "branch() at the start of the run: the lanes would not differ "
                                 "yet, so nothing forked (at(t, function() branch(...) end) forks at t)");
  } else if (requests.fork > 0 && !fork_request_) {
    const std::int64_t now = simulation_->observables().step;
    fork_request_ = ForkRequest{requests.fork, requests.fork_label,
                                line_running_ ? now : now - 1, journal_.size(),
                                line_running_ ? std::optional<std::string>(*line_running_)
                                              : std::nullopt};
    if (line_running_) --fork_request_->journal_size;  // the line itself is the fork's
  }
  for (const auto& name : requests.snapshots) {
    bookmark(name);
    log(LogLine::Kind::kInfo, "bookmark " + name + " at t = " +
                                  tui::format_number(simulation_->observables().rain_time));
  }
  if (requests.next_avalanche) {
    if (accept_restore_)
      next_avalanche_request_ = true;
    else if (!next_avalanche_refused_)  // once: a script may ask at every event
      log(LogLine::Kind::kInfo, "next_avalanche(): only the live view slows down for an avalanche; "
                                "the run goes on at full speed");
    next_avalanche_refused_ = next_avalanche_refused_ || !accept_restore_;
  }
  if (requests.restore) {
    if (accept_restore_)
      restore_request_ = requests.restore;
    else
      log(LogLine::Kind::kWarning, "restore(\"" + *requests.restore +
                                       "\"): only the live view rewinds; the run goes on");
  }
  for (const auto& request : requests.exports) {
    if (request.kind == "plots") {
      log(LogLine::Kind::kInfo, export_now());
    } else if (writer_) {
      writer_->flush();
      log(LogLine::Kind::kInfo, "data written to " + writer_->dir().string());
    } else {
      log(LogLine::Kind::kInfo, "export.csv(): no output folder (run with --out DIR)");
    }
  }
  if (requests.stop) finish(RunStatus::kCompleted);
}

bool Runner::step(const engine::Simulation::BetweenSubsteps& between_substeps) {
  poll();
  replay_due();
  if (status_ != RunStatus::kRunning) return false;
  try {
    simulation_->step(between_substeps);
  } catch (const engine::NumericalError& error) {
    log(LogLine::Kind::kError, std::string("numerical failure: ") + error.what());
    if (first_error_.empty()) first_error_ = log_.back().text;
    finish(RunStatus::kNumericalError);
    return false;
  }
  if (writer_) {
    try {
      writer_->write_step(*simulation_);
    } catch (const exporter::OutputError& error) {  // a full disk ends the run, not the process
      output_error_ = error.what();
      log(LogLine::Kind::kError, output_error_);
      finish(RunStatus::kInterrupted);
      return false;
    }
  }
  note_events();
  try {
    handle(scenario_->after_step(*simulation_));
  } catch (const script::ScriptError& error) {
    script_error(error);  // without script_errors_pause: the run ends here
  } catch (const script::Interrupted& interruption) {  // the step's rows are written already
    log(LogLine::Kind::kWarning, interruption.what());
    finish(RunStatus::kInterrupted);
  }
  if (status_ != RunStatus::kRunning) return false;
  const auto& o = simulation_->observables();
  if (o.rain_time >= until_ - 1e-9 || o.dynamics_time >= dynamics_limit_) {
    if (o.dynamics_time >= dynamics_limit_)
      log(LogLine::Kind::kInfo, "stopped at the dynamics-clock limit (the slope kept sliding)");
    finish(RunStatus::kCompleted);
    return false;
  }
  return true;
}

void Runner::apply(const engine::Command& command) {
  record({simulation_->observables().step, command});
  try {
    simulation_->apply(command);
  } catch (const std::invalid_argument& error) {
    log(LogLine::Kind::kWarning, std::string("rejected: ") + error.what());
  }
}

void Runner::replay(const JournalEntry& entry) {
  if (const auto* line = std::get_if<LuaLine>(&entry.what)) run_lua(line->code);
  else if (const auto* side = std::get_if<BranchSide>(&entry.what)) take_branch_side(side->ordinal);
  else apply(std::get<engine::Command>(entry.what));
}

void Runner::replay_due() {
  const std::int64_t now = simulation_->observables().step;
  while (status_ == RunStatus::kRunning && replayed_ < options_.journal.size() &&
         options_.journal[replayed_].step <= now)
    replay(options_.journal[replayed_++]);
}

void Runner::record(JournalEntry entry) {
  if (status_ != RunStatus::kRunning) return;  // nothing follows the end to replay it into
  journal_.push_back(std::move(entry));
  if (!replaying_) write_session();
}

void Runner::write_session() {
  if (!writer_ || session_failed_) return;
  try {
    write_file_atomically(writer_->dir() / "session.lua", session_lua(*this));
  } catch (const std::exception& error) {
    session_failed_ = true;
    log(LogLine::Kind::kWarning, std::string(error.what()) + " (the run goes on without it)");
  }
}

void Runner::take_branch_side(int ordinal) {
  record({simulation_->observables().step, BranchSide{ordinal}});
  scenario_->take_branch_side(ordinal);
}

void Runner::run_lua(const std::string& code) {
  record({simulation_->observables().step, LuaLine{code}});
  line_running_ = &code;
  struct Clear {
    const std::string*& line;
    ~Clear() { line = nullptr; }
  } clear{line_running_};
  try {
    handle(scenario_->run_line(*simulation_, code));
  } catch (const script::ScriptError& error) {
    // A mistake typed on the ':' line never ends the run, whatever the policy.
    log_script_error(error);
    if (options_.script_errors_pause) {
      pause_request_ = PauseRequest::kScriptError;
      log(LogLine::Kind::kWarning, "paused (space resumes)");
    }
  } catch (const script::Interrupted& interruption) {
    log(LogLine::Kind::kWarning, interruption.what());
    finish(RunStatus::kInterrupted);
  }
}

std::string Runner::export_now(ExportMode mode) {
  if (!writer_) return "export: no output folder (start with --out DIR)";
  if (export_job_.valid()) return "export: the previous export is still running";
  try {
    // The folder read back must be complete: a snapshot writes particles.csv and run.json now.
    writer_->snapshot(*simulation_, status_name(status_), run_message(), wall_seconds());
    auto data = std::make_shared<const exporter::RunData>(exporter::read_run_folder(writer_->dir()));
    exporter::PlotOptions plot_options;
    plot_options.out_dir = writer_->dir() / "plots";
    const std::filesystem::path log_file = writer_->dir() / "log.txt";
    // Runs on the export thread: touches nothing of the runner.
    auto plot = [data, plot_options, log_file]() -> ExportOutcome {
      ExportOutcome out;
      try {
        exporter::PlotReport report = exporter::write_plots(*data, plot_options);
        std::ostringstream m;
        m << "plots: " << report.written.size() << " files in " << plot_options.out_dir.string();
        if (!report.notes.empty())
          m << " (" << report.notes.size() << " note" << (report.notes.size() == 1 ? "" : "s")
            << " in " << log_file.string() << ")";
        out.summary = m.str();
        out.notes = std::move(report.notes);
      } catch (const std::exception& error) {
        out.summary = std::string("export failed: ") + error.what();
      }
      return out;
    };
    if (mode == ExportMode::kWait) {
      ExportOutcome outcome = plot();
      for (auto& note : outcome.notes) log(LogLine::Kind::kDetail, "plot note: " + note);
      return outcome.summary;
    }
    export_job_ = std::async(std::launch::async, plot);
    return "exporting: data flushed in " + writer_->dir().string() + ", plots on their way to " +
           plot_options.out_dir.string();
  } catch (const std::exception& error) {
    return std::string("export failed: ") + error.what();
  }
}

void Runner::poll() {
  if (!export_job_.valid()) return;
  if (export_job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  ExportOutcome outcome = export_job_.get();
  for (auto& note : outcome.notes) log(LogLine::Kind::kDetail, "plot note: " + note);
  log(outcome.summary.rfind("export failed", 0) == 0 ? LogLine::Kind::kWarning : LogLine::Kind::kInfo,
      outcome.summary);
}

void Runner::finish(RunStatus status) {
  if (status_ != RunStatus::kRunning) return;
  status_ = status;
  for (const std::string& line : assets_summary(*simulation_)) log(LogLine::Kind::kInfo, "asset " + line);
  if (!writer_) return;
  write_session();
  try {
    writer_->finish(*simulation_, status_name(status), run_message(), wall_seconds());
  } catch (const std::exception& error) {
    if (output_error_.empty()) output_error_ = error.what();
    log(LogLine::Kind::kError, error.what());
  }
}

RunSnapshot Runner::snapshot(std::string name) const {
  const auto& o = simulation_->observables();
  return {std::move(name), o.step, o.rain_time, o.dynamics_time, journal_,
          std::make_shared<const engine::Simulation>(*simulation_)};
}

std::filesystem::path Runner::lane_folder(std::filesystem::path out_dir) const {
  if (!out_dir.empty() || options_.out_dir.empty()) return out_dir;
  return next_free_folder(options_.out_dir);
}

void Runner::step_replay_to(std::int64_t step, const Progress& progress, std::int64_t total) {
  constexpr std::int64_t kChunk = 200;  // steps between progress calls
  for (;;) {
    const std::int64_t done = simulation_->observables().step;
    if (done >= step) return;
    if (progress && done % kChunk == 0) progress(done, total);
    if (!this->step())
      throw std::runtime_error("restore: the replayed run ended (" + std::string(status_name(status_)) +
                               ") at step " + std::to_string(simulation_->observables().step) +
                               ", before step " + std::to_string(step));
  }
}

std::unique_ptr<Runner> Runner::replay(std::filesystem::path out_dir, const Journal& journal,
                                       std::size_t entries, std::int64_t step,
                                       const engine::Simulation* check, const Progress& progress,
                                       std::int64_t total) const {
  RunOptions options = options_;
  options.out_dir = std::move(out_dir);
  // The entries are replayed by step(), each at its step (replay_due), then those due at `step`.
  options.journal.assign(journal.begin(),
                         journal.begin() + static_cast<std::ptrdiff_t>(std::min(entries, journal.size())));
  std::unique_ptr<Runner> fresh(new Runner(std::move(options), true));
  fresh->step_replay_to(step, progress, total);
  fresh->replay_due();
  if (check) {
    const std::string difference = first_difference(fresh->simulation(), *check);
    if (!difference.empty())
      throw std::logic_error("internal error: the replay to step " + std::to_string(step) +
                             " differs from the snapshot in " + difference +
                             " (state outside the journal changed the run; please report it)");
  }
  return fresh;
}

void Runner::end_replay(const Runner& from) {
  replaying_ = false;
  write_session();
  pause_request_ = PauseRequest::kNone;
  restore_request_.reset();
  fork_request_.reset();
  next_avalanche_request_ = false;
  bookmarks_ = from.bookmarks_;
  accept_restore_ = from.accept_restore_;
  publish_bookmarks();
}

std::unique_ptr<Runner> Runner::restore(const RunSnapshot& snapshot, const Progress& progress,
                                        std::int64_t target_step) const {
  const std::int64_t target = std::max(target_step, snapshot.step);
  std::unique_ptr<Runner> fresh =
      replay(lane_folder({}), snapshot.journal, snapshot.journal.size(), snapshot.step,
             snapshot.simulation.get(), progress, target);
  fresh->step_replay_to(target, progress, target);
  if (progress) progress(target, target);
  fresh->end_replay(*this);
  return fresh;
}

std::optional<Runner::ForkRequest> Runner::take_fork_request() {
  std::optional<ForkRequest> request = std::move(fork_request_);
  fork_request_.reset();
  return request;
}

std::unique_ptr<Runner> Runner::fork(const ForkRequest& request, const Progress& progress,
                                     std::filesystem::path out_dir) const {
  const std::int64_t now = simulation_->observables().step;
  std::unique_ptr<Runner> lane = replay(lane_folder(std::move(out_dir)), journal_,
                                        request.journal_size, request.step, nullptr, progress, now);
  lane->end_replay(*this);
  lane->take_branch_side(request.ordinal);
  if (request.line) lane->run_lua(*request.line);  // its branch() call runs fn there
  else lane->step();                               // so does the callback's, in this step
  if (progress) progress(now, now);
  return lane;
}

std::unique_ptr<Runner> Runner::fork(const Change& change, const Progress& progress,
                                     std::filesystem::path out_dir) const {
  const std::int64_t now = simulation_->observables().step;
  std::unique_ptr<Runner> lane = replay(lane_folder(std::move(out_dir)), journal_, journal_.size(),
                                        now, simulation_.get(), progress, now);
  if (progress) progress(now, now);
  lane->end_replay(*this);
  if (const auto* line = std::get_if<LuaLine>(&change)) lane->run_lua(line->code);
  else lane->apply(std::get<engine::Command>(change));
  return lane;
}

void Runner::bookmark(std::string name) {
  RunSnapshot taken = snapshot(name);
  const auto same = [&](const RunSnapshot& s) { return s.name == name; };
  bookmarks_.erase(std::remove_if(bookmarks_.begin(), bookmarks_.end(), same), bookmarks_.end());
  bookmarks_.push_back(std::move(taken));
  publish_bookmarks();
}

const RunSnapshot* Runner::find_bookmark(const std::string& name) const {
  for (const RunSnapshot& s : bookmarks_)
    if (s.name == name) return &s;
  return nullptr;
}

std::optional<std::string> Runner::take_restore_request() {
  std::optional<std::string> request = std::move(restore_request_);
  restore_request_.reset();
  return request;
}

void Runner::publish_bookmarks() {
  std::vector<script::BookmarkInfo> list;
  for (const RunSnapshot& s : bookmarks_) list.push_back({s.name, s.step, s.rain_time, s.dynamics_time});
  scenario_->set_bookmarks(std::move(list));
}

}  // namespace rainslide::app
