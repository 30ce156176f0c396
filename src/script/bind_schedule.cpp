// Lua bindings for scheduling in simulation time: at, every, when, on_event, on_step, on_start,
// and lessons (coroutines that wait: wait, wait_until, wait_event, wait_for).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "script/bindings.hpp"

namespace rainslide::script {
namespace {

Clock check_clock(lua_State* L, int idx) {
  static const char* const kClocks[] = {"rain", "dynamics", nullptr};
  return luaL_checkoption(L, idx, "rain", kClocks) == 0 ? Clock::kRain : Clock::kDynamics;
}

void check_room(lua_State* L, Context& c) {
  if (c.callback_count() >= kMaxCallbacks)
    luaL_error(L, "too many callbacks registered (at most %d)", static_cast<int>(kMaxCallbacks));
}

// Anchors the value at idx in the registry.
int anchor(lua_State* L, int idx) {
  lua_pushvalue(L, idx);
  return luaL_ref(L, LUA_REGISTRYINDEX);
}

int l_at(lua_State* L) {
  const double time = luaL_checknumber(L, 1);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  const Clock clock = check_clock(L, 3);
  luaL_argcheck(L, std::isfinite(time), 1, "time must be finite");
  Context& c = context(L);
  check_room(L, c);
  const int ref = anchor(L, 2);
  if (!guarded(c, [&] {
        Timer timer;
        timer.ref = ref;
        timer.clock = clock;
        timer.next = time;
        timer.site = site_of(L, 2);
        c.timers.push_back(std::move(timer));
      })) {
    luaL_unref(L, LUA_REGISTRYINDEX, ref);
    return raise(L, c);
  }
  return 0;
}

int l_every(lua_State* L) {
  const double interval = luaL_checknumber(L, 1);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  const Clock clock = check_clock(L, 3);
  luaL_argcheck(L, interval > 0 && std::isfinite(interval), 1, "interval must be a time > 0");
  Context& c = context(L);
  check_room(L, c);
  const int ref = anchor(L, 2);
  if (!guarded(c, [&] {
        Timer timer;
        timer.ref = ref;
        timer.clock = clock;
        timer.start = c.now(clock);
        timer.interval = interval;
        timer.next = timer.start + interval;
        timer.site = site_of(L, 2);
        c.timers.push_back(std::move(timer));
      })) {
    luaL_unref(L, LUA_REGISTRYINDEX, ref);
    return raise(L, c);
  }
  return 0;
}

int l_when(lua_State* L) {
  luaL_checktype(L, 1, LUA_TFUNCTION);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  Context& c = context(L);
  check_room(L, c);
  const int condition = anchor(L, 1);
  const int action = anchor(L, 2);
  if (!guarded(c, [&] {
        Watch watch;
        watch.condition = condition;
        watch.action = action;
        watch.site = site_of(L, 1);
        c.watches.push_back(std::move(watch));
      })) {
    luaL_unref(L, LUA_REGISTRYINDEX, condition);
    luaL_unref(L, LUA_REGISTRYINDEX, action);
    return raise(L, c);
  }
  return 0;
}

int add_handler(lua_State* L, std::vector<Handler> Context::*list, int fn) {
  luaL_checktype(L, fn, LUA_TFUNCTION);
  Context& c = context(L);
  check_room(L, c);
  const int ref = anchor(L, fn);
  if (!guarded(c, [&] { (c.*list).push_back({ref, site_of(L, fn), {}}); })) {
    luaL_unref(L, LUA_REGISTRYINDEX, ref);
    return raise(L, c);
  }
  return 0;
}

int l_on_event(lua_State* L) {
  static const char* const kKinds[] = {"start", "end", "hit", nullptr};
  const int kind = luaL_checkoption(L, 1, nullptr, kKinds);
  return add_handler(L, kind == 0   ? &Context::on_event_start
                        : kind == 1 ? &Context::on_event_end
                                    : &Context::on_hit,
                     2);
}

int l_on_step(lua_State* L) { return add_handler(L, &Context::on_step, 1); }

int l_on_start(lua_State* L) {
  if (context(L).phase != Phase::kSetup)
    return luaL_error(L, "on_start() belongs at the top of the file (the run has started)");
  return add_handler(L, &Context::on_start, 1);
}

int l_lesson(lua_State* L) {
  luaL_checktype(L, 1, LUA_TFUNCTION);
  Context& c = context(L);
  check_room(L, c);
  lua_State* thread = lua_newthread(L);
  const int ref = luaL_ref(L, LUA_REGISTRYINDEX);
  lua_pushvalue(L, 1);
  lua_xmove(L, thread, 1);  // the lesson's body, started when the run starts
  if (!guarded(c, [&] {
        Lesson lesson;
        lesson.thread_ref = ref;
        lesson.thread = thread;
        lesson.site = site_of(L, 1);
        c.lessons.push_back(std::move(lesson));
      })) {
    luaL_unref(L, LUA_REGISTRYINDEX, ref);
    return raise(L, c);
  }
  return 0;
}

// The lesson running on L, or an error naming `what`.
Lesson& current_lesson(lua_State* L, Context& c, const char* what) {
  if (c.current_lesson < 0 ||
      c.lessons[static_cast<std::size_t>(c.current_lesson)].thread != L)
    luaL_error(L, "%s() only works in the body of a lesson(function() ... end)", what);
  return c.lessons[static_cast<std::size_t>(c.current_lesson)];
}

int l_wait_until(lua_State* L) {
  const double time = luaL_checknumber(L, 1);
  const Clock clock = check_clock(L, 2);
  luaL_argcheck(L, time == time, 1, "time is not a number (NaN): the lesson would never resume");
  Context& c = context(L);
  Lesson& lesson = current_lesson(L, c, "wait_until");
  lesson.wait = Wait::kTime;
  lesson.clock = clock;
  lesson.until = time;
  return lua_yield(L, 0);
}

int l_wait(lua_State* L) {
  const double duration = luaL_checknumber(L, 1);
  const Clock clock = check_clock(L, 2);
  luaL_argcheck(L, duration >= 0, 1, "duration must be >= 0");
  Context& c = context(L);
  Lesson& lesson = current_lesson(L, c, "wait");
  lesson.wait = Wait::kTime;
  lesson.clock = clock;
  lesson.until = c.now(clock) + duration;
  return lua_yield(L, 0);
}

// After the wait: the event that started (or ended) is returned to the lesson.
int wait_event_done(lua_State* L, int /*status*/, lua_KContext index) {
  Context& c = context(L);
  require_simulation(L, c, "wait_event()");
  const auto& events = c.sim->events();
  if (static_cast<std::size_t>(index) >= events.size()) return 0;
  push_event(L, events[static_cast<std::size_t>(index)]);
  return 1;
}

int l_wait_event(lua_State* L) {
  static const char* const kKinds[] = {"start", "end", nullptr};
  const int kind = luaL_checkoption(L, 1, "start", kKinds);
  Context& c = context(L);
  Lesson& lesson = current_lesson(L, c, "wait_event");
  require_simulation(L, c, "wait_event()");
  const auto& events = c.sim->events();
  lesson.wait = kind == 0 ? Wait::kEventStart : Wait::kEventEnd;
  lesson.events = kind == 0 ? events.size() : ended_events(events);
  return lua_yieldk(L, 0, static_cast<lua_KContext>(lesson.events), wait_event_done);
}

int l_wait_for(lua_State* L) {
  luaL_checktype(L, 1, LUA_TFUNCTION);
  Context& c = context(L);
  current_lesson(L, c, "wait_for");
  const int ref = anchor(L, 1);
  Lesson& lesson = current_lesson(L, c, "wait_for");
  lesson.wait = Wait::kCondition;
  lesson.condition = ref;
  return lua_yield(L, 0);
}

// callbacks(): one table per callback {kind, where = "file:line", state, error}; the prelude
// gives the list a __tostring for the ':' line.
int l_callbacks(lua_State* L) {
  Context& c = context(L);
  if (!guarded(c, [&] { c.listing = list_callbacks(c); })) return raise(L, c);
  lua_createtable(L, static_cast<int>(std::min<std::size_t>(c.listing.size(), 1u << 20)), 0);
  for (std::size_t k = 0; k < c.listing.size(); ++k) {
    const CallbackInfo& info = c.listing[k];
    lua_createtable(L, 0, 4);
    lua_pushstring(L, info.kind.c_str());
    lua_setfield(L, -2, "kind");
    lua_pushfstring(L, "%s:%d", info.file.c_str(), info.line);
    lua_setfield(L, -2, "where");
    lua_pushstring(L, state_name(info.state));
    lua_setfield(L, -2, "state");
    if (!info.error.empty()) {
      lua_pushstring(L, info.error.c_str());
      lua_setfield(L, -2, "error");
    }
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  return 1;
}

}  // namespace

std::size_t ended_events(const std::vector<engine::EventRecord>& events) {
  return events.empty() || !events.back().ongoing() ? events.size() : events.size() - 1;
}

void open_schedule_api(lua_State* L, int base) {
  static const luaL_Reg functions[] = {
      {"at", l_at},           {"every", l_every},         {"when", l_when},
      {"on_event", l_on_event}, {"on_step", l_on_step},   {"on_start", l_on_start},
      {"lesson", l_lesson},   {"wait", l_wait},           {"wait_until", l_wait_until},
      {"wait_event", l_wait_event}, {"wait_for", l_wait_for}, {"callbacks", l_callbacks},
      {nullptr, nullptr}};
  lua_pushvalue(L, base);
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
}

}  // namespace rainslide::script
