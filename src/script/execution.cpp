// Protected execution of script code and the conversion of failures into ScriptError.
#include "script/execution.hpp"

#include <cstring>

#include "script/bindings.hpp"
#include "script/sandbox.hpp"

namespace rainslide::script {
namespace {

// The worker's main function: prepares and calls the task's Lua code. No C++ objects here.
int l_invoke(lua_State* L) {
  auto* task = static_cast<Task*>(lua_touserdata(L, 1));
  Context& c = context(L);
  switch (task->kind) {
    case TaskKind::kChunk: {
      const int status =
          c.from_file ? luaL_loadfilex(L, c.source.c_str(), "t")
                      : luaL_loadbufferx(L, c.source.data(), c.source.size(), c.chunk_name.c_str(), "t");
      if (status != LUA_OK) return lua_error(L);
      lua_rawgeti(L, LUA_REGISTRYINDEX, c.env_ref);
      lua_setupvalue(L, -2, 1);
      lua_call(L, 0, 0);
      return 0;
    }
    case TaskKind::kCall:
      lua_rawgeti(L, LUA_REGISTRYINDEX, task->ref);
      lua_call(L, 0, 0);
      return 0;
    case TaskKind::kCondition:
      lua_rawgeti(L, LUA_REGISTRYINDEX, task->ref);
      lua_call(L, 0, 1);
      task->truthy = lua_toboolean(L, -1);
      return 0;
    case TaskKind::kEvent:
      lua_rawgeti(L, LUA_REGISTRYINDEX, task->ref);
      push_event(L, c.sim->events()[task->event]);
      lua_call(L, 1, 0);
      return 0;
    case TaskKind::kHit:
      lua_rawgeti(L, LUA_REGISTRYINDEX, task->ref);
      push_hit(L, *c.sim, c.sim->hits()[task->event]);
      lua_call(L, 1, 0);
      return 0;
    case TaskKind::kPaint: {
      lua_rawgeti(L, LUA_REGISTRYINDEX, task->ref);
      return paint_now(L, c, task->field, lua_gettop(L));
    }
    case TaskKind::kSummary:
      lua_rawgeti(L, LUA_REGISTRYINDEX, task->ref);
      push_run_digest(L, c, *task->digest);
      lua_call(L, 1, 1);
      return read_summary(L, c, task->figures);
    case TaskKind::kRainStop:  // handled on the C++ side
      return 0;
    case TaskKind::kLine: {
      const std::string& code = *task->code;
      lua_pushliteral(L, "return ");
      lua_pushlstring(L, code.data(), code.size());
      lua_concat(L, 2);
      std::size_t length = 0;
      const char* expression = lua_tolstring(L, -1, &length);
      if (luaL_loadbufferx(L, expression, length, "=(console)", "t") != LUA_OK) {
        lua_pop(L, 1);  // not an expression: run it as a statement
        if (luaL_loadbufferx(L, code.data(), code.size(), "=(console)", "t") != LUA_OK)
          return lua_error(L);
      }
      lua_rawgeti(L, LUA_REGISTRYINDEX, c.env_ref);
      lua_setupvalue(L, -2, 1);
      const int before = lua_gettop(L) - 1;
      lua_call(L, 0, LUA_MULTRET);
      const int results = lua_gettop(L) - before;
      if (results == 0) return 0;
      lua_rawgeti(L, LUA_REGISTRYINDEX, c.format_ref);
      lua_insert(L, before + 1);
      lua_call(L, results, 1);
      return 1;
    }
  }
  return 0;
}

int l_traceback(lua_State* L) {
  luaL_traceback(L, static_cast<lua_State*>(lua_touserdata(L, 1)), nullptr, 0);
  return 1;
}

int l_new_worker(lua_State* L) {
  Context& c = context(L);
  lua_State* thread = lua_newthread(L);
  c.worker_ref = luaL_ref(L, LUA_REGISTRYINDEX);
  c.worker = thread;
  return 0;
}

bool is_prelude(const char* source) { return std::strcmp(source, "[rainslide]") == 0; }

std::string mebibytes(std::size_t bytes) {
  const double mib = static_cast<double>(bytes) / (1 << 20);
  char text[32];
  std::snprintf(text, sizeof text, "%.4g MiB", mib);
  return text;
}

// Builds the error of a thread that failed (its stack is still there to inspect).
ScriptError describe_failure(Context& c, lua_State* thread, int status, const Site& fallback) {
  std::string message;
  if (c.budget_exhausted)  // whatever error came out of it (a refused allocation, say)
    message = c.fatal_message;
  else if (status == LUA_YIELD)
    message = "a callback may not yield (use lesson() for code that waits)";
  else if (lua_type(thread, -1) == LUA_TSTRING)
    message = lua_tostring(thread, -1);
  else
    message = std::string("(error object is a ") + luaL_typename(thread, -1) + " value)";

  // The innermost line of script code, for messages that carry none (memory, error(x, 0)).
  std::string frame_file;
  int frame_line = 0;
  lua_Debug ar;
  for (int level = 0; lua_getstack(thread, level, &ar); ++level) {
    lua_getinfo(thread, "Sl", &ar);
    if (ar.currentline > 0 && !is_prelude(ar.short_src)) {
      frame_file = ar.short_src;
      frame_line = ar.currentline;
      break;
    }
  }

  // luaL_traceback allocates: run it protected, with some memory lent past the cap.
  std::string traceback;
  c.memory.limit += kErrorHeadroom;
  lua_pushcfunction(c.L, l_traceback);
  lua_pushlightuserdata(c.L, thread);
  if (lua_pcall(c.L, 1, 1, 0) == LUA_OK && lua_type(c.L, -1) == LUA_TSTRING)
    traceback = lua_tostring(c.L, -1);
  lua_pop(c.L, 1);
  c.memory.limit -= kErrorHeadroom;

  std::string file, text;
  int line = 0;
  const bool memory =
      !c.budget_exhausted && (status == LUA_ERRMEM || message == "not enough memory");
  if (memory) {
    text = "memory limit of " + mebibytes(c.options.memory_limit) +
           " exceeded (the script holds too much data)";
  } else if (split_location(message, file, line, text)) {
    // An error the prelude raised on behalf of a script call is the script's line.
    if (is_prelude(file.c_str()) && frame_line > 0) {
      file = frame_file;
      line = frame_line;
    }
    return ScriptError(text, file, line, traceback);
  } else {
    text = message;
  }
  if (frame_line > 0) return ScriptError(text, frame_file, frame_line, traceback);
  return ScriptError(text, fallback.file, fallback.line, traceback);
}

void ensure_worker(Context& c) {
  if (c.worker) return;
  lua_pushcfunction(c.L, l_new_worker);
  if (lua_pcall(c.L, 0, 0, 0) != LUA_OK) {
    lua_pop(c.L, 1);
    throw ScriptError("memory limit of " + mebibytes(c.options.memory_limit) + " exceeded",
                      c.display_name(), 0, "");
  }
}

}  // namespace

void run_task(Context& c, Task& task) {
  ensure_worker(c);
  lua_State* worker = c.worker;
  lua_settop(worker, 0);
  lua_pushcfunction(worker, l_invoke);
  lua_pushlightuserdata(worker, &task);
  c.painting = false;
  arm_budget(c, worker);
  int results = 0;
  c.callback_running = true;
  const int status = lua_resume(worker, c.L, 1, &results);
  c.callback_running = false;
  if (status == LUA_OK) {
    if (task.kind == TaskKind::kLine && results > 0 && lua_type(worker, -1) == LUA_TSTRING)
      task.text = lua_tostring(worker, -1);
    lua_settop(worker, 0);
    return;
  }
  const bool interrupted = c.interrupted;
  ScriptError error = describe_failure(c, worker, status, task.site);
  // The failed worker is dropped (its stack and garbage go with it); a new one comes next time.
  luaL_unref(c.L, LUA_REGISTRYINDEX, c.worker_ref);
  c.worker = nullptr;
  c.worker_ref = LUA_NOREF;
  if (interrupted) throw Interrupted(error.what());
  throw error;
}

void resume_lesson(Context& c, std::size_t k) {
  lua_State* thread = c.lessons[k].thread;
  c.lessons[k].wait = Wait::kFinished;  // a wait_*() call below says otherwise
  arm_budget(c, thread);
  c.current_lesson = static_cast<int>(k);
  int results = 0;
  c.callback_running = true;
  const int status = lua_resume(thread, c.L, 0, &results);
  c.callback_running = false;
  c.current_lesson = -1;
  Lesson& lesson = c.lessons[k];
  if (status == LUA_YIELD) {
    lua_pop(thread, results);
    // A bare coroutine.yield() in a lesson waits for the next step.
    if (lesson.wait == Wait::kFinished) {
      lesson.wait = Wait::kTime;
      lesson.clock = Clock::kDynamics;
      lesson.until = -1;
    }
    return;
  }
  lesson.wait = Wait::kFinished;
  if (status == LUA_OK) {
    lua_settop(thread, 0);
    luaL_unref(c.L, LUA_REGISTRYINDEX, lesson.thread_ref);
    lesson.thread_ref = LUA_NOREF;
    lesson.thread = nullptr;
    return;
  }
  const bool interrupted = c.interrupted;
  ScriptError error = describe_failure(c, thread, status, lesson.site);
  luaL_unref(c.L, LUA_REGISTRYINDEX, lesson.thread_ref);
  lesson.thread_ref = LUA_NOREF;
  lesson.thread = nullptr;
  if (interrupted) throw Interrupted(error.what());
  throw error;
}

}  // namespace rainslide::script
