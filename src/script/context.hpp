// What one scenario's interpreter shares with its C++ side (internal to the script layer).
//
// Discipline (Debian's liblua5.4 is C: errors are longjmps). In a lua_CFunction, no C++ object
// with a destructor may be alive across a Lua call that can raise (luaL_check*, allocation,
// lua_call, luaL_error). C++ work therefore runs inside guarded(), which may use only
// non-raising reads (lua_type, lua_to* on strings/numbers/booleans, lua_next, lua_rawlen,
// lua_rawgeti, lua_pushvalue/pop, lua_getinfo "Sl"), catches every exception into
// Context::error, and returns; the C function then raises with raise().
#pragma once

#include <lua.hpp>

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/params.hpp"
#include "engine/rng.hpp"
#include "engine/simulation.hpp"
#include "script/scenario.hpp"
#include "script/session.hpp"

namespace rainslide::script {

enum class Clock { kRain, kDynamics };
enum class Phase { kSetup, kRunning };

// Where a callback was written, for errors that have no better location.
struct Site {
  std::string file;
  int line = 0;
};

struct Timer {  // at() and every()
  int ref = LUA_NOREF;
  Clock clock = Clock::kRain;
  double start = 0;     // [time] every(): the clock when registered
  double interval = 0;  // [time] every(): > 0; at(): 0
  std::int64_t count = 0;  // every(): firings so far
  double next = 0;      // [time] next due time
  bool done = false;
  Site site;
  std::string failure;  // non-empty: it failed and is disabled (kept for callbacks())
};

struct Watch {  // when()
  int condition = LUA_NOREF;
  int action = LUA_NOREF;
  bool done = false;
  Site site;
  std::string failure;  // as Timer::failure
};

struct Handler {  // on_start, on_step, on_event
  int ref = LUA_NOREF;
  Site site;
  std::string failure;  // as Timer::failure
};

enum class Wait { kNotStarted, kTime, kEventStart, kEventEnd, kCondition, kFinished };

struct Lesson {  // lesson(): a coroutine resumed when its wait is over
  int thread_ref = LUA_NOREF;
  lua_State* thread = nullptr;
  Wait wait = Wait::kNotStarted;
  Clock clock = Clock::kRain;
  double until = 0;           // kTime
  std::size_t events = 0;     // kEventStart / kEventEnd: count when the wait began
  int condition = LUA_NOREF;  // kCondition
  Site site;
  std::string failure;  // as Timer::failure (the lesson is kFinished)
};

struct DeferredPaint {  // paint() at the top level, applied when the run starts
  engine::SurfaceField field = engine::SurfaceField::kCohesion;
  int ref = LUA_NOREF;
  Site site;
};

struct MemoryLimit {
  std::size_t used = 0;   // [bytes] allocated by the interpreter now
  std::size_t limit = 0;  // [bytes] allocations beyond this fail (Lua raises "not enough memory")
};

inline constexpr int kHookInterval = 1000;             // instructions between budget checks
inline constexpr std::size_t kErrorHeadroom = 1u << 20;  // [bytes] lent while reporting errors
inline constexpr std::size_t kMaxMessages = 1000;      // per call, so C++ memory stays bounded
inline constexpr std::size_t kMaxMessageLength = 4096;
inline constexpr std::size_t kMaxCallbacks = 100000;
inline constexpr std::size_t kFinishedKept = 50;  // finished callbacks callbacks() still lists

struct Context {
  Context() { error.reserve(1024); }
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  ScenarioOptions options;
  MemoryLimit memory;
  lua_State* L = nullptr;       // main thread: owns everything
  lua_State* worker = nullptr;  // runs callbacks; replaced after an error
  int worker_ref = LUA_NOREF;
  int env_ref = LUA_NOREF;      // the scenario's _ENV
  int base_ref = LUA_NOREF;     // API + libraries: the __index of every _ENV
  int format_ref = LUA_NOREF;   // prelude's formatter of ':' line results
  int loaded_ref = LUA_NOREF;   // require() cache

  // Instruction budget of the run in progress.
  std::uint64_t budget_left = 0;
  bool budget_exhausted = false;  // or interrupted: the callback can only end
  bool interrupted = false;       // ScenarioOptions::interrupt_requested said so
  bool callback_running = false;  // inside run_task / resume_lesson: allocations are charged
  char fatal_message[512] = {};  // the budget error, re-raised by pcall wrappers

  // The script.
  std::string source;        // the file path (from_file) or the code
  bool from_file = false;
  std::string chunk_name;    // "@scenarios/x.lua": what messages show, after the '@'
  std::filesystem::path script_dir;

  // What the top level decided.
  Phase phase = Phase::kSetup;
  engine::Params params;
  std::string preset = "default";
  std::string reading{engine::kDefaultReading};
  bool scenario_called = false;
  bool set_called = false;
  std::string name;
  double until = 3000;
  std::optional<Session> session;  // session{}: the file is a recorded run (bind_session.cpp)
  engine::Rng rng;  // math.random

  // The run.
  engine::Simulation* sim = nullptr;  // only during attach/after_step/run_line
  StepRequests pending;
  std::vector<BookmarkInfo> bookmarks;  // the app's, plus snapshot() calls not yet taken
  std::optional<SweepSpec> sweep;       // sweep{} of a sweep file
  int sweep_summary_ref = LUA_NOREF;    // its summary function
  int branch_calls = 0;                 // branch(fn) calls so far (their ordinals: 1, 2, ...)
  std::vector<int> branch_sides;        // ordinals this run is the branch side of
  std::vector<Timer> timers;
  std::vector<Watch> watches;
  std::vector<Handler> on_start, on_step, on_event_start, on_event_end, on_hit;
  std::vector<Lesson> lessons;
  std::vector<DeferredPaint> paints;
  std::vector<engine::Command> setup_commands;  // assets and interventions of the top level
  std::deque<CallbackInfo> finished;  // the latest finished (or failed paint) entries, oldest first
  std::size_t events_started = 0;  // events whose start callbacks ran
  std::size_t events_ended = 0;    // leading events whose end callbacks ran
  std::size_t hits_seen = 0;       // hits whose on_event("hit") callbacks ran
  int current_lesson = -1;         // index of the lesson being resumed
  bool painting = false;
  Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic> paint_buffer;

  std::string error;    // message for raise()
  std::string scratch;  // a path for require()
  std::vector<CallbackInfo> listing;  // callbacks() builds its answer here, outside Lua calls

  [[nodiscard]] std::string display_name() const { return chunk_name.substr(1); }
  [[nodiscard]] std::size_t callback_count() const;
  // Current time on a clock (0 before the run).
  [[nodiscard]] double now(Clock clock) const;
  // Stores message into error without allocating beyond its reserve; returns false.
  bool fail(std::string_view message) noexcept;
  void say(std::string_view message);
};

Context& context(lua_State* L);

// Runs C++ work that calls no raising Lua API; an exception becomes c.error and false.
template <class F>
bool guarded(Context& c, F&& work) noexcept {
  try {
    work();
    return true;
  } catch (const std::exception& e) {
    return c.fail(e.what());
  } catch (...) {
    return c.fail("internal error");
  }
}

// Raises c.error at the calling script line ("file:line: " is added by luaL_error).
int raise(lua_State* L, Context& c);


// The candidate closest to name.
std::string nearest(std::string_view name, const std::vector<std::string_view>& candidates);

// Every callback, as Scenario::callbacks() and callbacks() in Lua list them.
std::vector<CallbackInfo> list_callbacks(const Context& c);

// Remembers a finished callback for callbacks() (at most kFinishedKept of them).
void note_finished(Context& c, CallbackInfo info);

// Records where the function at stack index idx was defined (non-raising).
Site site_of(lua_State* L, int idx);

}  // namespace rainslide::script
