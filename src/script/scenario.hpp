// A scenario script: sandboxed Lua 5.4 that sets parameters and schedules what happens in a run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "script/script_error.hpp"
#include "script/session.hpp"

namespace rainslide::script {

struct Context;  // the interpreter and its schedule (script/context.hpp, internal)

struct ScenarioOptions {
  // The app's own lua/ folder. require("x") looks for <lua_dir>/x.lua, then x.lua in the
  // scenario's own folder; nothing else. Empty: only the scenario's folder.
  std::filesystem::path lua_dir;
  // Lua VM instructions allowed per callback run (and for the top level, and per ':' line).
  std::uint64_t instruction_budget = 100'000'000;
  // [bytes] cap on everything the interpreter allocates.
  std::size_t memory_limit = 64u << 20;
  // Overrides the script's seed (the run's Params::seed and math.random).
  std::optional<std::uint64_t> seed;
  // Overrides the script's reading of the paper (scenario{ reading = ... }); empty: the script's,
  // else the default one (engine::kDefaultReading).
  std::string reading;
  // false: after_step() and attach() throw on the first failing callback (a headless run ends
  // there). true: the failing callback is disabled (kept, listed by callbacks(), never run
  // again), its error comes back in StepRequests::errors and the rest of the step's callbacks
  // run (the live view pauses and the lesson goes on).
  bool disable_failing_callbacks = false;
  // Polled with the instruction budget (every 1000 Lua instructions, and during pattern
  // matching): once it returns true, the code running ends and the call that ran it
  // (load, attach, after_step, run_line) throws script::Interrupted. The app passes its signal
  // flag's reader (SIGINT, SIGTERM); null: never.
  bool (*interrupt_requested)() = nullptr;
};

struct ExportRequest {
  std::string kind;  // "csv" or "plots"
  std::string name;  // as the script gave it (letters, digits, '_', '-', '.'); may be empty
};

// A callback that failed and was disabled (ScenarioOptions::disable_failing_callbacks).
struct CallbackFailure {
  ScriptError error;
  std::size_t after_messages = 0;  // how many of StepRequests::messages came before it
};

// What the script asked of the app since the last call, in order.
struct StepRequests {
  std::vector<std::string> messages;  // say()/print() output and ':' line results
  std::vector<CallbackFailure> errors;  // only with disable_failing_callbacks
  bool pause = false;                 // pause()
  std::vector<ExportRequest> exports; // export.csv() / export.plots()
  bool stop = false;                  // stop(): end the run
  std::vector<std::string> snapshots; // snapshot(name): bookmarks to take after this call
  std::optional<std::string> restore; // restore(name): the last one asked for
  bool next_avalanche = false;        // next_avalanche(): run to the next event, watch it, pause
  int fork = 0;                       // branch(fn): the ordinal of the first call asking to fork
  std::string fork_label;             // its label (branch(fn, label)), or "" for none
};

// A bookmark as bookmarks() lists it (the app keeps the snapshots themselves).
struct BookmarkInfo {
  std::string name;
  std::int64_t step = 0;
  double rain_time = 0;       // [time]
  double dynamics_time = 0;   // [time]
};

// A sweep file's sweep{} (docs/sweeps.md, "Sweep files"): the same as the command line's options.
struct SweepSpec {
  std::string scenario;             // a preset, or a file relative to the sweep file's folder
  std::vector<std::string> vary;    // "NAME=FROM:TO:STEP" or "NAME=v1,v2", in order
  std::string seeds;                // "1..20", "1,4,9"; "" for the command line's default
  double horizon = -1;              // [time] rain clock; < 0: the scenario's
  std::vector<std::string> sets;    // "KEY=VALUE", sorted by key
  std::string reading;              // "" for the scenario's
  bool has_summary = false;         // summary = function(run) ... end
};

// What a sweep file's summary(run) sees of one finished run (plain data; the app fills it from
// the run folder).
struct RunDigest {
  std::vector<std::pair<std::string, double>> figures;   // the sweep's own summary figures
  std::vector<std::pair<std::string, double>> params;    // every numeric parameter
  std::vector<std::pair<std::string, double>> final;     // the last time-series row
  std::vector<engine::EventRecord> events;
  std::vector<engine::TriggerRecord> triggers;
  std::vector<double> x, y, x0, y0;                      // [length] final and initial positions
};

// One registered callback, as callbacks() lists it.
struct CallbackInfo {
  enum class State { kActive, kDisabled, kDone };
  std::string kind;   // "at(12)", "every(5)", "when", "on_step", "on_start", "on_event(start)",
                      // "lesson", "paint"
  std::string file;   // where its function was defined
  int line = 0;
  State state = State::kActive;
  std::string error;  // kDisabled: "file:line: message" of the failure
};
const char* state_name(CallbackInfo::State state);  // "active", "disabled", "done"

class Scenario {
 public:
  // Loads (text only) and runs the top level, which sets parameters and registers callbacks.
  // Throws ScriptError (syntax, run-time, parameter, budget or memory errors).
  static std::unique_ptr<Scenario> load(const std::filesystem::path& file,
                                        const ScenarioOptions& options);
  // Same from a string; chunk_name is what messages show as the file (e.g. "scenarios/x.lua").
  static std::unique_ptr<Scenario> load_string(const std::string& code,
                                               const std::string& chunk_name,
                                               const ScenarioOptions& options);
  ~Scenario();
  Scenario(const Scenario&) = delete;
  Scenario& operator=(const Scenario&) = delete;

  // Parameters after the top level: the preset (or defaults) plus the script's set{} calls,
  // with options.seed applied. Valid (engine::validate passed).
  [[nodiscard]] engine::Params params() const;
  // scenario{ name = ... }, or the file stem.
  [[nodiscard]] std::string name() const;
  // [time] scenario{ horizon = ... } on the rain clock; 3000 when the script does not say.
  [[nodiscard]] double until() const;
  // The reading the parameters started from (engine::reading_names()).
  [[nodiscard]] std::string reading() const;
  // The recorded run when the file is a session (its top level called session{}), else null.
  [[nodiscard]] const Session* session() const;

  // The simulation now exists (built from params(), possibly with overrides): applies paint()
  // calls made at the top level, runs on_start callbacks and starts lessons up to their first
  // wait. Requests they make are returned by the next after_step(). Throws ScriptError
  // (unless disable_failing_callbacks: then failures come with the next after_step()).
  void attach(engine::Simulation& sim);
  // Call after every engine step: runs everything due, in this order: on_event callbacks
  // (starts, then ends), at/every timers in time order, when() conditions, on_step callbacks,
  // lessons whose wait is over. A failing callback is disabled; without
  // disable_failing_callbacks it throws ScriptError, the rest of that step's callbacks are
  // skipped and requests made so far come with the next call.
  StepRequests after_step(engine::Simulation& sim);
  // Every callback still registered (active or disabled), then the most recent finished ones.
  [[nodiscard]] std::vector<CallbackInfo> callbacks() const;
  // Runs one line of Lua (the UI's ':' line) in the scenario's environment; an expression's
  // value comes back as a message. Throws ScriptError (file "(console)").
  StepRequests run_line(engine::Simulation& sim, const std::string& code);
  // The bookmarks the app holds, for bookmarks() and restore()'s check of the name.
  void set_bookmarks(std::vector<BookmarkInfo> bookmarks);
  // From now on the ordinal-th branch(fn) call (1, 2, ...) runs fn instead of asking to fork:
  // this run is the new lane of that fork.
  void take_branch_side(int ordinal);
  // "" when code compiles as a Lua chunk (text only), else the parser's message, naming
  // chunk_name as the file. Runs nothing.
  [[nodiscard]] static std::string syntax_error(const std::string& code, const std::string& chunk_name);
  // The file's sweep{}, when it is a sweep file rather than a scenario.
  [[nodiscard]] const std::optional<SweepSpec>& sweep_spec() const;
  // Calls the sweep file's summary(run) for one run; its table of name = number comes back
  // sorted by name. Throws ScriptError (the function's errors, a non-number value, the budget).
  std::vector<std::pair<std::string, double>> summarize(const RunDigest& run);
  // branch(fn) calls so far.
  [[nodiscard]] int branch_calls() const;

 private:
  explicit Scenario(std::unique_ptr<Context> context);
  std::unique_ptr<Context> context_;
};

}  // namespace rainslide::script
