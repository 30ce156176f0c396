// Scenario: loads a script into its sandbox and runs its callbacks at the right simulation times.
#include "script/scenario.hpp"

#include <algorithm>
#include <cstdio>

#include "engine/param_table.hpp"
#include "script/context.hpp"
#include "script/bindings.hpp"
#include "script/execution.hpp"
#include "script/sandbox.hpp"

namespace rainslide::script {
namespace {

// Attaches the simulation for the duration of one call.
class SimulationScope {
 public:
  SimulationScope(Context& c, engine::Simulation& sim) : c_(c) { c_.sim = &sim; }
  ~SimulationScope() { c_.sim = nullptr; }
  SimulationScope(const SimulationScope&) = delete;
  SimulationScope& operator=(const SimulationScope&) = delete;

 private:
  Context& c_;
};

StepRequests take_requests(Context& c) {
  StepRequests out = std::move(c.pending);
  c.pending = StepRequests{};
  return out;
}

// A time counts as reached when the clock is within a thousandth of a step of it, so that
// accumulated rounding of the clock (t = 0.01 + 0.01 + ...) never costs a whole step.
bool reached(const Context& c, Clock clock, double time) {
  return c.now(clock) >= time - 1e-3 * c.sim->params().dt;
}

Task make_task(TaskKind kind, int ref, const Site& site) {
  Task task;
  task.kind = kind;
  task.ref = ref;
  task.site = site;
  return task;
}

// A callback failed: it stays registered but disabled, with its error. Then the failure is
// thrown (the run ends at the first error) or reported with the step's requests (the live
// view pauses, the rest of the step's callbacks run).
void fail_callback(Context& c, std::string& failure, const ScriptError& error) {
  failure = error.what();
  if (!c.options.disable_failing_callbacks) throw error;
  c.pending.errors.push_back({error, c.pending.messages.size()});
}

void run_handlers(Context& c, std::vector<Handler> Context::*list, TaskKind kind,
                  std::size_t event) {
  const std::size_t count = (c.*list).size();  // handlers added now run from the next step
  for (std::size_t k = 0; k < count && !c.pending.stop; ++k) {
    if (!(c.*list)[k].failure.empty()) continue;
    Task task = make_task(kind, (c.*list)[k].ref, (c.*list)[k].site);
    task.event = event;
    try {
      run_task(c, task);
    } catch (const ScriptError& error) {
      fail_callback(c, (c.*list)[k].failure, error);  // indexed again: the list may have grown
    }
  }
}

void run_events(Context& c) {
  const auto& events = c.sim->events();
  while (c.events_started < events.size() && !c.pending.stop) {
    const std::size_t index = c.events_started++;
    run_handlers(c, &Context::on_event_start, TaskKind::kEvent, index);
  }
  while (c.events_ended < c.events_started && !events[c.events_ended].ongoing() &&
         !c.pending.stop) {
    const std::size_t index = c.events_ended++;
    run_handlers(c, &Context::on_event_end, TaskKind::kEvent, index);
  }
  const auto& hits = c.sim->hits();
  while (c.hits_seen < hits.size() && !c.pending.stop)
    run_handlers(c, &Context::on_hit, TaskKind::kHit, c.hits_seen++);
}

void run_timers(Context& c) {
  // Due timers in order of due time, then of registration.
  std::vector<std::size_t> due;
  for (std::size_t k = 0; k < c.timers.size(); ++k)
    if (!c.timers[k].done && c.timers[k].failure.empty() &&
        reached(c, c.timers[k].clock, c.timers[k].next))
      due.push_back(k);
  std::stable_sort(due.begin(), due.end(),
                   [&](std::size_t a, std::size_t b) { return c.timers[a].next < c.timers[b].next; });
  for (const std::size_t k : due) {
    if (c.pending.stop) return;
    Timer& timer = c.timers[k];
    const int ref = timer.ref;
    const Site site = timer.site;
    if (timer.interval > 0) {
      // Next multiple of the interval after now (one call per step at most). An interval
      // shorter than a step counts as one step, so this catch-up loop stays short:
      // every(1e-300, fn) runs fn once a step, as it would anyway.
      const double interval = std::max(timer.interval, c.sim->params().dt);
      do {
        ++timer.count;
        timer.next = timer.start + static_cast<double>(timer.count + 1) * interval;
      } while (reached(c, timer.clock, timer.next));
    } else {
      timer.done = true;  // consumed before it runs: an error does not repeat it
    }
    if (ref == LUA_NOREF) {
      c.sim->apply(engine::SetRainIntensity{0.0});  // a preset's rain stop (sim1b)
      continue;
    }
    Task task = make_task(TaskKind::kCall, ref, site);
    try {
      run_task(c, task);
    } catch (const ScriptError& error) {
      fail_callback(c, c.timers[k].failure, error);
    }
  }
}

void run_watches(Context& c) {
  const std::size_t count = c.watches.size();
  for (std::size_t k = 0; k < count && !c.pending.stop; ++k) {
    if (c.watches[k].done || !c.watches[k].failure.empty()) continue;
    Task condition = make_task(TaskKind::kCondition, c.watches[k].condition, c.watches[k].site);
    try {
      run_task(c, condition);
      if (!condition.truthy) continue;
      c.watches[k].done = true;
      Task action = make_task(TaskKind::kCall, c.watches[k].action, c.watches[k].site);
      run_task(c, action);
    } catch (const ScriptError& error) {
      fail_callback(c, c.watches[k].failure, error);
    }
  }
}

bool lesson_ready(Context& c, std::size_t k) {
  const auto& events = c.sim->events();
  const Lesson& lesson = c.lessons[k];
  switch (lesson.wait) {
    case Wait::kNotStarted: return true;
    case Wait::kTime: return reached(c, lesson.clock, lesson.until);
    case Wait::kEventStart: return events.size() > lesson.events;
    case Wait::kEventEnd: return ended_events(events) > lesson.events;
    case Wait::kCondition: {
      Task condition = make_task(TaskKind::kCondition, lesson.condition, lesson.site);
      run_task(c, condition);  // may register more lessons: index again afterwards
      if (!condition.truthy) return false;
      luaL_unref(c.L, LUA_REGISTRYINDEX, c.lessons[k].condition);
      c.lessons[k].condition = LUA_NOREF;
      return true;
    }
    case Wait::kFinished: return false;
  }
  return false;
}

// A lesson whose code failed ends there (a coroutine cannot go on after an error).
void fail_lesson(Context& c, std::size_t k, const ScriptError& error) {
  Lesson& lesson = c.lessons[k];
  lesson.wait = Wait::kFinished;
  if (lesson.condition != LUA_NOREF) luaL_unref(c.L, LUA_REGISTRYINDEX, lesson.condition);
  lesson.condition = LUA_NOREF;
  if (lesson.thread_ref != LUA_NOREF) luaL_unref(c.L, LUA_REGISTRYINDEX, lesson.thread_ref);
  lesson.thread_ref = LUA_NOREF;
  lesson.thread = nullptr;
  fail_callback(c, lesson.failure, error);
}

void start_or_resume(Context& c, std::size_t k) {
  try {
    if (lesson_ready(c, k)) resume_lesson(c, k);
  } catch (const ScriptError& error) {
    fail_lesson(c, k, error);
  }
}

void run_lessons(Context& c) {
  const std::size_t count = c.lessons.size();
  for (std::size_t k = 0; k < count && !c.pending.stop; ++k)
    if (c.lessons[k].wait != Wait::kFinished) start_or_resume(c, k);
}

std::string timer_kind(const Timer& t) {
  char text[64];
  std::snprintf(text, sizeof text, "%s(%g%s)", t.interval > 0 ? "every" : "at",
                t.interval > 0 ? t.interval : t.next, t.clock == Clock::kDynamics ? ", dynamics" : "");
  return text;
}

CallbackInfo info(std::string kind, const Site& site, const std::string& failure, bool done) {
  using State = CallbackInfo::State;
  const State state = !failure.empty() ? State::kDisabled : done ? State::kDone : State::kActive;
  return {std::move(kind), site.file, site.line, state, failure};
}

// Drops finished one-shot entries (their functions are released; callbacks() remembers the
// latest). Failed ones stay, disabled, so callbacks() lists them with their error.
void compact(Context& c) {
  auto timer_done = [&](const Timer& t) {
    if (!t.done || !t.failure.empty()) return false;
    if (t.ref != LUA_NOREF) {
      luaL_unref(c.L, LUA_REGISTRYINDEX, t.ref);
      note_finished(c, info(timer_kind(t), t.site, "", true));
    }
    return true;
  };
  c.timers.erase(std::remove_if(c.timers.begin(), c.timers.end(), timer_done), c.timers.end());
  auto watch_done = [&](const Watch& w) {
    if (!w.done || !w.failure.empty()) return false;
    luaL_unref(c.L, LUA_REGISTRYINDEX, w.condition);
    luaL_unref(c.L, LUA_REGISTRYINDEX, w.action);
    note_finished(c, info("when", w.site, "", true));
    return true;
  };
  c.watches.erase(std::remove_if(c.watches.begin(), c.watches.end(), watch_done), c.watches.end());
  auto lesson_done = [&](const Lesson& l) {
    if (l.wait != Wait::kFinished || !l.failure.empty()) return false;
    note_finished(c, info("lesson", l.site, "", true));
    return true;
  };
  c.lessons.erase(std::remove_if(c.lessons.begin(), c.lessons.end(), lesson_done), c.lessons.end());
}

std::unique_ptr<Context> make_context(const ScenarioOptions& options, std::string chunk_name) {
  auto c = std::make_unique<Context>();
  c->options = options;
  if (!options.reading.empty()) c->reading = options.reading;
  c->params = engine::preset("default", c->reading);
  if (options.seed) c->params.seed = *options.seed;
  c->rng = engine::Rng(c->params.seed, engine::kScriptStream);
  c->chunk_name = "@" + chunk_name;
  c->name = std::filesystem::path(chunk_name).stem().string();
  c->script_dir = std::filesystem::path(chunk_name).parent_path();
  return c;
}

void run_top_level(Context& c) {
  open_sandbox(c);
  Task task = make_task(TaskKind::kChunk, LUA_NOREF, Site{c.display_name(), 0});
  run_task(c, task);
  if (c.session && (c.scenario_called || c.set_called || c.callback_count() > 0 || !c.paints.empty()))
    throw ScriptError("session{} stands alone in its file: no scenario{}, set{} or callbacks "
                      "(the recorded scenario is inside it)", c.display_name(), 0, "");
  try {
    engine::validate(c.params);
  } catch (const std::invalid_argument& e) {
    throw ScriptError(e.what(), c.display_name(), 0, "");
  }
}

}  // namespace

const char* state_name(CallbackInfo::State state) {
  switch (state) {
    case CallbackInfo::State::kActive: return "active";
    case CallbackInfo::State::kDisabled: return "disabled";
    case CallbackInfo::State::kDone: return "done";
  }
  return "?";
}

std::vector<CallbackInfo> list_callbacks(const Context& c) {
  std::vector<CallbackInfo> out;
  const bool started = c.phase == Phase::kRunning;
  for (const Timer& t : c.timers)
    if (t.ref != LUA_NOREF) out.push_back(info(timer_kind(t), t.site, t.failure, t.done));
  for (const Watch& w : c.watches) out.push_back(info("when", w.site, w.failure, w.done));
  for (const Handler& h : c.on_start) out.push_back(info("on_start", h.site, h.failure, started));
  for (const Handler& h : c.on_step) out.push_back(info("on_step", h.site, h.failure, false));
  for (const Handler& h : c.on_event_start)
    out.push_back(info("on_event(start)", h.site, h.failure, false));
  for (const Handler& h : c.on_event_end)
    out.push_back(info("on_event(end)", h.site, h.failure, false));
  for (const Handler& h : c.on_hit) out.push_back(info("on_event(hit)", h.site, h.failure, false));
  for (const Lesson& l : c.lessons)
    out.push_back(info("lesson", l.site, l.failure, l.wait == Wait::kFinished));
  out.insert(out.end(), c.finished.begin(), c.finished.end());
  return out;
}

Scenario::Scenario(std::unique_ptr<Context> context) : context_(std::move(context)) {}
Scenario::~Scenario() = default;

std::unique_ptr<Scenario> Scenario::load(const std::filesystem::path& file,
                                         const ScenarioOptions& options) {
  auto c = make_context(options, file.string());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw ScriptError("cannot open the scenario file (no such file)", file.string(), 0, "");
  c->source = file.string();
  c->from_file = true;
  run_top_level(*c);
  return std::unique_ptr<Scenario>(new Scenario(std::move(c)));
}

std::unique_ptr<Scenario> Scenario::load_string(const std::string& code,
                                                const std::string& chunk_name,
                                                const ScenarioOptions& options) {
  auto c = make_context(options, chunk_name);
  c->source = code;
  run_top_level(*c);
  return std::unique_ptr<Scenario>(new Scenario(std::move(c)));
}

engine::Params Scenario::params() const {
  engine::Params p = context_->params;
  if (context_->options.seed) p.seed = *context_->options.seed;
  return p;
}

std::vector<CallbackInfo> Scenario::callbacks() const { return list_callbacks(*context_); }

std::string Scenario::name() const { return context_->name; }
double Scenario::until() const { return context_->until; }
std::string Scenario::reading() const { return context_->reading; }
const Session* Scenario::session() const {
  return context_->session ? &*context_->session : nullptr;
}

void Scenario::attach(engine::Simulation& sim) {
  Context& c = *context_;
  SimulationScope scope(c, sim);
  c.phase = Phase::kRunning;
  c.rng = engine::Rng(sim.params().seed, engine::kScriptStream);
  c.events_started = c.events_ended = 0;
  c.hits_seen = 0;
  const auto paints = std::move(c.paints);
  c.paints.clear();
  for (const DeferredPaint& paint : paints) {
    Task task = make_task(TaskKind::kPaint, paint.ref, paint.site);
    task.field = paint.field;
    std::string failure;
    try {
      run_task(c, task);
    } catch (const ScriptError& error) {
      luaL_unref(c.L, LUA_REGISTRYINDEX, paint.ref);
      note_finished(c, info("paint", paint.site, error.what(), true));
      fail_callback(c, failure, error);
      continue;
    }
    luaL_unref(c.L, LUA_REGISTRYINDEX, paint.ref);
  }
  // Assets and interventions of the top level, in the order written, on the painted fields.
  for (const engine::Command& command : c.setup_commands) sim.apply(command);
  c.setup_commands.clear();
  run_handlers(c, &Context::on_start, TaskKind::kCall, 0);
  const std::size_t count = c.lessons.size();
  for (std::size_t k = 0; k < count; ++k)
    if (c.lessons[k].wait == Wait::kNotStarted) start_or_resume(c, k);
  compact(c);
}

StepRequests Scenario::after_step(engine::Simulation& sim) {
  Context& c = *context_;
  SimulationScope scope(c, sim);
  if (c.phase == Phase::kSetup) c.phase = Phase::kRunning;
  run_events(c);
  if (!c.pending.stop) run_timers(c);
  if (!c.pending.stop) run_watches(c);
  if (!c.pending.stop) run_handlers(c, &Context::on_step, TaskKind::kCall, 0);
  if (!c.pending.stop) run_lessons(c);
  compact(c);
  return take_requests(c);
}

void Scenario::take_branch_side(int ordinal) { context_->branch_sides.push_back(ordinal); }

std::string Scenario::syntax_error(const std::string& code, const std::string& chunk_name) {
  const std::unique_ptr<lua_State, decltype(&lua_close)> L(luaL_newstate(), &lua_close);
  if (!L) throw std::bad_alloc();
  const std::string name = "=" + chunk_name;
  if (luaL_loadbufferx(L.get(), code.data(), code.size(), name.c_str(), "t") == LUA_OK) return "";
  const char* message = lua_tostring(L.get(), -1);
  return message ? message : "syntax error";
}

const std::optional<SweepSpec>& Scenario::sweep_spec() const { return context_->sweep; }

std::vector<std::pair<std::string, double>> Scenario::summarize(const RunDigest& run) {
  Context& c = *context_;
  if (c.sweep_summary_ref == LUA_NOREF) return {};
  Task task = make_task(TaskKind::kSummary, c.sweep_summary_ref, Site{c.display_name(), 0});
  task.digest = &run;
  run_task(c, task);
  std::sort(task.figures.begin(), task.figures.end());
  return std::move(task.figures);
}

int Scenario::branch_calls() const { return context_->branch_calls; }

void Scenario::set_bookmarks(std::vector<BookmarkInfo> bookmarks) {
  context_->bookmarks = std::move(bookmarks);
}

StepRequests Scenario::run_line(engine::Simulation& sim, const std::string& code) {
  Context& c = *context_;
  SimulationScope scope(c, sim);
  Task task = make_task(TaskKind::kLine, LUA_NOREF, Site{"(console)", 1});
  task.code = &code;
  run_task(c, task);
  if (!task.text.empty()) c.say(task.text);
  return take_requests(c);
}

}  // namespace rainslide::script
