// The one runner loop behind both the live view and `rainslide run`: scenario, engine, outputs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <fstream>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "app/snapshot.hpp"
#include "engine/simulation.hpp"
#include "tui/log.hpp"

namespace rainslide::script {
class Scenario;
class ScriptError;
struct StepRequests;
}
namespace rainslide::exporter {
class RunWriter;
}

namespace rainslide::app {

struct RunOptions {
  std::string scenario = "default";   // a preset name or a path to a .lua scenario
  double until = -1;                  // [time] rain-clock horizon; < 0: the scenario's own
  double dynamics_limit = -1;         // [time] safety horizon on the dynamics clock; < 0: auto
  std::filesystem::path out_dir;      // empty: no files written
  std::optional<std::uint64_t> seed;  // overrides the scenario's seed
  std::string reading;                // overrides the scenario's reading of the paper; "": its own
  std::vector<std::pair<std::string, std::string>> overrides;  // --set key=value, in order
  double frame_interval = -1;         // [time] extended-XYZ frames every this; < 0: none
  double event_frame_interval = -1;   // [time] and every this on the dynamics clock while an
                                      // event runs (--frames-during-events); < 0: none
  bool vtk = false;                   // each frame also as VTK (frames/*.vtp, frames.pvd)
  int quiet_stride = 10;              // write a timeseries row every this many quiet steps
                                      // (steps with motion or triggers are always written)
  std::filesystem::path initial_frames;  // start from the last frame of this .xyz instead
  std::filesystem::path lua_dir;      // the app's own Lua library (require looks there)
  std::string version = "unknown";    // recorded in every output
  // false (headless): the first script error ends the run (kScriptError, exit 3). true (the
  // live view): a script error pauses the run instead; the failing callback is disabled
  // (callbacks() lists it) and the rest of the scenario goes on when the run resumes.
  bool script_errors_pause = false;
  // Read while script code runs (script::ScenarioOptions::interrupt_requested): true ends the
  // running callback and the run (kInterrupted, outputs complete up to the step). Null: never.
  bool (*interrupt_requested)() = nullptr;
  // Set by a session or snapshot file (app/session.hpp): the scenario's text (scenario is then
  // the name it ran under, for messages and require), and the journal the run replays, each
  // entry at its step (step() applies those due first). Also how restore() replays.
  std::optional<std::string> scenario_source;
  Journal journal;
};

using LogLine = tui::LogEntry;  // the one log line type (tui/log.hpp)

enum class RunStatus { kRunning, kCompleted, kInterrupted, kScriptError, kNumericalError };
// "running", "completed", "interrupted", "script_error", "numerical_error": run.json's status;
// the view shows it with spaces for the underscores.
const char* status_name(RunStatus status);
// What the run's assets met (docs/classroom.md "Assets at risk"): one line per asset, "NAME: not
// hit" or "NAME: hit by event E (P particles, KE ... on arrival, the event's peak ...)".
std::vector<std::string> assets_summary(const engine::Simulation& sim);

// Why the run asks the view to pause.
enum class PauseRequest { kNone, kScript, kScriptError };

class Runner {
 public:
  // The reading the run's parameters started from.
  [[nodiscard]] const std::string& reading() const { return reading_; }
  // Loads the scenario, applies overrides, builds the simulation and opens the output folder.
  // Throws std::invalid_argument (bad parameter), script::ScriptError (bad script) or
  // std::runtime_error (unwritable folder) with a message naming the culprit.
  explicit Runner(RunOptions options);
  // Loads and validates what the constructor would (the scenario's parse and top level, the
  // overrides), without building the simulation or touching the output folder; throws the
  // same errors. A reload checks the edited file with it before ending the old run.
  static void check(const RunOptions& options);
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  // One engine step plus the scenario's callbacks and the outputs. Returns false once the run
  // is over (horizon reached, or an error: see status()). Script and numerical errors do not
  // throw: they end the run (status(), outputs flushed) or, with script_errors_pause, ask for
  // a pause (take_pause_request()); either way with error lines in the log. between_substeps
  // is the engine's viewer (engine::Simulation::step): the live view draws there.
  bool step(const engine::Simulation::BetweenSubsteps& between_substeps = {});
  // Applies a command from the UI before the next step (same path as script commands).
  void apply(const engine::Command& command);
  // Runs a line of Lua in the scenario's sandbox (the UI's ':' line). Errors become log lines
  // (and a pause request with script_errors_pause); the run goes on either way.
  void run_lua(const std::string& code);
  // Applies one journal entry as it was first applied (apply, run_lua or take_branch_side).
  void replay(const JournalEntry& entry);
  // From now on this run is the branch side of the scenario's ordinal-th branch(fn) call.
  void take_branch_side(int ordinal);
  // Adds a line to the log (and to DIR/log.txt when there is an output folder).
  void log(LogLine::Kind kind, std::string text);
  void finish(RunStatus status);  // flush everything, write run.json; idempotent
  // Flushes the run folder and writes the plots into DIR/plots; returns a line for the viewer
  // saying where they went (or why not: no output folder, gnuplot missing ...) and how many
  // notes the fits and plots left; the notes themselves are kDetail lines (DIR/log.txt).
  // Never throws.
  // kBackground returns at once after the folder is read back: fits and gnuplot run on another
  // thread (they take seconds on a long run) and the outcome arrives in log() through poll().
  enum class ExportMode { kWait, kBackground };
  std::string export_now(ExportMode mode = ExportMode::kWait);
  // Collects a finished background export into the log; cheap, call it every frame.
  void poll();

  [[nodiscard]] const engine::Simulation& simulation() const { return *simulation_; }
  [[nodiscard]] const RunOptions& options() const { return options_; }
  [[nodiscard]] double until() const { return until_; }
  [[nodiscard]] RunStatus status() const { return status_; }
  // Why a file of the output folder could not be written ("" when all were): headless exit 5.
  [[nodiscard]] const std::string& output_error() const { return output_error_; }
  // The scenario asked to pause (pause(), or a script error with script_errors_pause); clears
  // the request.
  [[nodiscard]] PauseRequest take_pause_request();
  // Bounded (the oldest lines go first); sequence numbers survive the trimming.
  [[nodiscard]] const tui::LogBuffer& log() const { return log_; }
  [[nodiscard]] std::size_t script_errors() const { return script_errors_; }
  [[nodiscard]] const std::string& scenario_name() const { return scenario_name_; }
  [[nodiscard]] std::uint64_t seed() const { return simulation_->params().seed; }

  // Snapshots and rewind (docs/architecture.md, "Snapshots and rewind"). Lua cannot be copied,
  // so a restore replays: a fresh run from the same options replays the journal (every apply()
  // and run_lua(), at the step each took effect before) and steps to the snapshot's step.
  //
  // The engine now (copied) and the journal so far. Changes nothing of the run.
  [[nodiscard]] RunSnapshot snapshot(std::string name = "") const;
  // progress(done, total) is called between chunks of replayed steps (the view's progress line).
  using Progress = std::function<void(std::int64_t done, std::int64_t total)>;
  // A fresh run that writes to next_free_folder(out_dir) (none when this run writes none),
  // replays snapshot.journal and steps to snapshot.step, then checks its engine against the
  // snapshot's copy bit for bit; then steps on silently to target_step if that is later (e.g.
  // just before an event started). Its journal is the snapshot's: what came after is dropped.
  // Bookmarks carry over (each holds its own journal, so any of them can be restored later).
  // During the replay the scenario's log lines go to log.txt only (as details) and its pause,
  // export, snapshot and restore requests are dropped. Throws std::logic_error naming what
  // differs when the replayed engine is not the snapshot's (an internal error: something
  // changed the run outside the journal), std::runtime_error when the replayed run ended first,
  // and what the constructor throws.
  [[nodiscard]] std::unique_ptr<Runner> restore(const RunSnapshot& snapshot,
                                                const Progress& progress = {},
                                                std::int64_t target_step = -1) const;
  [[nodiscard]] const Journal& journal() const { return journal_; }
  // Applies the entries of options().journal due at this step (step() does so before each
  // step; after stepping to a snapshot's step, the entries of that step are due too).
  void replay_due();
  // The scenario's text as this run loaded it (session.lua embeds it); none for a preset.
  [[nodiscard]] const std::optional<std::string>& scenario_text() const { return scenario_text_; }
  // Named snapshots ('b' in the view, snapshot(name) in Lua); a name taken again is replaced.
  void bookmark(std::string name);
  [[nodiscard]] const std::vector<RunSnapshot>& bookmarks() const { return bookmarks_; }
  [[nodiscard]] const RunSnapshot* find_bookmark(const std::string& name) const;
  // The live view performs the scenario's restore(name) requests (take_restore_request());
  // without accepting them (headless) a request is refused with a warning and the run goes on.
  void accept_restore_requests(bool accept) { accept_restore_ = accept; }
  // The scenario's next_avalanche() since the last call (live view only, like restore).
  [[nodiscard]] bool take_next_avalanche_request() {
    const bool asked = next_avalanche_request_;
    next_avalanche_request_ = false;
    return asked;
  }
  [[nodiscard]] std::optional<std::string> take_restore_request();

  // Branches (docs/architecture.md, "Branches"): a fork makes a second run, a lane, that
  // replays this one to the fork's step and from there differs by one thing. The lanes then
  // step in lockstep (one step each in turn, so on the same dynamics clock).
  //
  // A branch(fn) call that asked to fork: where it was, so the new lane can replay to there.
  struct ForkRequest {
    int ordinal = 0;                  // which branch() call of the run (1, 2, ...)
    std::string label;                // branch(fn, label), or ""
    std::int64_t step = 0;            // steps before the call: of its callback's step, or now
    std::size_t journal_size = 0;     // journal entries before the call
    std::optional<std::string> line;  // the ':' line the call was in (none: a callback)
  };
  [[nodiscard]] std::optional<ForkRequest> take_fork_request();
  // The new lane of a fork: a fresh run writing to out_dir (empty: next_free_folder of this
  // run's folder; none when this run writes none) that replays this run to the request's step
  // and takes the branch side of its branch() call, where fn runs; it ends level with this run.
  // The second form differs by a command or a Lua line applied now instead (the view's "rain
  // stopped here", `--branch-at T --branch CODE`), and checks the replay against this run bit
  // for bit first. Throws what restore() throws.
  [[nodiscard]] std::unique_ptr<Runner> fork(const ForkRequest& request, const Progress& progress = {},
                                             std::filesystem::path out_dir = {}) const;
  using Change = std::variant<engine::Command, LuaLine>;
  [[nodiscard]] std::unique_ptr<Runner> fork(const Change& change, const Progress& progress = {},
                                             std::filesystem::path out_dir = {}) const;

 private:
  Runner(RunOptions options, bool replaying);
  // A fresh run (out_dir: empty for none) replaying the first `entries` of `journal` and
  // stepping to `step`; checked against `check` bit for bit when given. Still replaying_: call
  // end_replay() before stepping it on as a run of its own.
  [[nodiscard]] std::unique_ptr<Runner> replay(std::filesystem::path out_dir, const Journal& journal,
                                               std::size_t entries, std::int64_t step,
                                               const engine::Simulation* check,
                                               const Progress& progress, std::int64_t total) const;
  void step_replay_to(std::int64_t step, const Progress& progress, std::int64_t total);
  void end_replay(const Runner& from);
  [[nodiscard]] std::filesystem::path lane_folder(std::filesystem::path out_dir) const;
  void publish_bookmarks();
  void handle(const script::StepRequests& requests);
  void script_error(const script::ScriptError& error);  // pauses or ends the run
  void log_script_error(const script::ScriptError& error);
  [[nodiscard]] std::string run_message() const;
  void note_events();
  void record(JournalEntry entry);  // into the journal, and DIR/session.lua
  void write_session();             // DIR/session.lua now (a failure is a warning, once)
  double wall_seconds() const;
  RunOptions options_;
  std::string scenario_name_;
  std::string reading_;
  double until_ = 0;
  double dynamics_limit_ = 0;
  std::unique_ptr<engine::Simulation> simulation_;
  std::unique_ptr<script::Scenario> scenario_;
  std::unique_ptr<exporter::RunWriter> writer_;
  tui::LogBuffer log_{100000};     // lines kept in memory (log.txt keeps more)
  std::ofstream log_file_;          // DIR/log.txt: every line, details included (say(): kSaidKept)
  static constexpr std::size_t kSaidKept = 64u << 20;  // [bytes] of say() text log.txt keeps
  std::size_t said_bytes_ = 0;      // say() text in log.txt so far
  std::size_t said_dropped_ = 0;    // say() text beyond kSaidKept, not kept
  RunStatus status_ = RunStatus::kRunning;
  PauseRequest pause_request_ = PauseRequest::kNone;
  std::string first_error_;         // the first error, for run.json
  std::string output_error_;        // the first write failure of the output folder
  std::size_t script_errors_ = 0;   // script errors so far (each paused the run, or ended it)
  std::size_t events_noted_ = 0;    // events already announced in the log
  bool event_start_noted_ = false;
  std::size_t hits_noted_ = 0;      // asset hits already announced
  std::int64_t start_ns_ = 0;
  struct ExportOutcome {
    std::string summary;             // one line for the screen
    std::vector<std::string> notes;  // fit and plot notes: kDetail lines (log.txt only)
  };
  std::future<ExportOutcome> export_job_;  // a background export, if one is running
  Journal journal_;                   // what was applied from outside, in order
  std::size_t replayed_ = 0;          // entries of options_.journal applied so far
  std::optional<std::string> scenario_text_;
  bool session_failed_ = false;       // DIR/session.lua could not be written (said once)
  std::vector<RunSnapshot> bookmarks_;
  bool replaying_ = false;            // inside restore(): quiet, requests dropped
  bool accept_restore_ = false;
  std::optional<std::string> restore_request_;
  bool next_avalanche_request_ = false;
  bool next_avalanche_refused_ = false;  // the headless note was given
  std::optional<ForkRequest> fork_request_;
  const std::string* line_running_ = nullptr;  // the ':' line run_lua is running
  int start_branch_calls_ = 0;  // branch() calls made by the scenario's start (not forkable)
};

}  // namespace rainslide::app
