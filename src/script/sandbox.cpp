// The sandbox: only text chunks, a whitelisted standard library, require from two folders,
// a memory cap (lua_newstate with a limiting allocator, after ltests.c) and a count hook.
#include "script/sandbox.hpp"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <utility>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "script/bindings.hpp"
#include "script/pattern_match.hpp"
#include "script/prelude.hpp"

namespace rainslide::script {
namespace {

// Bytes allocated that count as one instruction: about what copying them costs, so that a loop
// of library calls that each build a large string (string.rep, .., table.concat, load) spends
// the budget at the pace it spends time.
constexpr std::size_t kBytesPerInstruction = 16;

bool spend(Context& c, std::uint64_t instructions);
void set_fatal_message(Context& c, const char* file, int line, const char* what);

// Allocations beyond the limit fail; Lua then collects garbage, retries, and raises
// "not enough memory" if it still cannot. While a callback runs, what it allocates is charged to
// its budget (and polls the interruption); once that ends the callback, allocations fail too, and
// the callback's error is the budget's (describe_failure reads c.fatal_message).
void* limited_alloc(void* ud, void* ptr, std::size_t old_size, std::size_t new_size) {
  auto& c = *static_cast<Context*>(ud);
  MemoryLimit* memory = &c.memory;
  const std::size_t old = ptr ? old_size : 0;
  if (new_size == 0) {
    std::free(ptr);
    memory->used -= old;
    return nullptr;
  }
  if (new_size > old) {
    if (memory->used - old + new_size > memory->limit) return nullptr;
    if (c.callback_running) {
      if (c.budget_exhausted) return nullptr;
      if (!spend(c, 1 + (new_size - old) / kBytesPerInstruction)) {
        set_fatal_message(c, nullptr, 0, "instructions, counting library calls by their work,");
        return nullptr;
      }
    }
  }
  void* block = std::realloc(ptr, new_size);
  if (!block) return nullptr;
  memory->used = memory->used - old + new_size;
  return block;
}

int panic(lua_State* L) {
  // Everything runs in protected mode; reaching this is a bug in the script layer.
  std::fprintf(stderr, "rainslide: unprotected Lua error: %s\n", lua_tostring(L, -1));
  std::abort();
}

// Where the running script is: the innermost Lua function at or above level.
void locate(lua_State* L, int level, lua_Debug* ar, const char*& file, int& line) {
  file = "?";
  line = 0;
  for (; lua_getstack(L, level, ar); ++level) {
    lua_getinfo(L, "Sl", ar);
    if (ar->currentline > 0) {
      file = ar->short_src;
      line = ar->currentline;
      return;
    }
  }
}

// The budget's error, or the interruption's, once: after it the callback can only end.
bool spend(Context& c, std::uint64_t instructions) {
  if (c.options.interrupt_requested && c.options.interrupt_requested()) {
    c.interrupted = true;
    return false;
  }
  if (c.budget_left > instructions) {
    c.budget_left -= instructions;
    return true;
  }
  c.budget_left = 0;
  return false;
}

// file == nullptr: no location (describe_failure then names the innermost script line).
void set_fatal_message(Context& c, const char* file, int line, const char* what) {
  char where[256] = "";
  if (file) std::snprintf(where, sizeof where, "%s:%d: ", file, line);
  if (c.interrupted)
    std::snprintf(c.fatal_message, sizeof c.fatal_message,
                  "%sinterrupted (SIGINT or SIGTERM) while this callback ran", where);
  else
    std::snprintf(c.fatal_message, sizeof c.fatal_message,
                  "%sinstruction budget exceeded (%" PRIu64 " %s in one callback: an endless loop?)",
                  where, c.options.instruction_budget, what);
  c.budget_exhausted = true;
}

[[noreturn]] void raise_fatal(lua_State* L, Context& c) {
  lua_pushstring(L, c.fatal_message);
  lua_error(L);
  std::abort();  // lua_error does not return
}

// Every kHookInterval instructions: charge the budget and poll the interruption; once either
// ends the callback, raise (and keep raising, so a pcall in the script cannot swallow it).
void count_hook(lua_State* L, lua_Debug* ar) {
  Context& c = context(L);
  if (!c.budget_exhausted) {
    const auto step = static_cast<std::uint64_t>(std::min<std::uint64_t>(
        kHookInterval, std::max<std::uint64_t>(1, c.options.instruction_budget)));
    if (spend(c, step)) return;
    lua_getinfo(L, "Sl", ar);
    set_fatal_message(c, ar->short_src, ar->currentline, "Lua instructions");
  }
  raise_fatal(L, c);
}

// --- base library replacements -------------------------------------------------------------

// require(name): <lua_dir>/name.lua, then name.lua next to the scenario; text chunks only.
const char* const kLoading = "rainslide.loading";

bool valid_module_name(const char* name) {
  const std::size_t n = std::strlen(name);
  if (n == 0 || n > 100 || name[0] == '.' || name[n - 1] == '.') return false;
  for (std::size_t i = 0; i < n; ++i) {
    const char ch = name[i];
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    ch == '_' || (ch == '.' && name[i + 1] != '.');
    if (!ok) return false;
  }
  return true;
}

bool resolve_module(Context& c, const char* name) {
  return guarded(c, [&] {
    std::string relative = name;
    std::replace(relative.begin(), relative.end(), '.', '/');
    relative += ".lua";
    std::vector<std::filesystem::path> folders;
    if (!c.options.lua_dir.empty()) folders.push_back(c.options.lua_dir);
    folders.push_back(c.script_dir.empty() ? std::filesystem::path(".") : c.script_dir);
    std::string looked;
    for (const auto& folder : folders) {
      const auto candidate = folder / relative;
      std::error_code ec;
      if (std::filesystem::is_regular_file(candidate, ec)) {
        c.scratch = candidate.string();
        return;
      }
      looked += (looked.empty() ? "" : ", ") + candidate.string();
    }
    throw std::runtime_error("module '" + std::string(name) + "' not found (looked for " + looked +
                             ")");
  });
}

int l_require(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  Context& c = context(L);
  if (!valid_module_name(name))
    return luaL_error(L, "require: '%s' is not a module name (letters, digits, '_' and '.')", name);
  lua_rawgeti(L, LUA_REGISTRYINDEX, c.loaded_ref);  // [loaded]
  const int loaded = lua_gettop(L);
  lua_getfield(L, loaded, name);
  if (lua_touserdata(L, -1) == kLoading)
    return luaL_error(L, "require: module '%s' requires itself (directly or through others)", name);
  if (!lua_isnil(L, -1)) return 1;
  lua_pop(L, 1);
  if (!resolve_module(c, name)) return raise(L, c);
  if (luaL_loadfilex(L, c.scratch.c_str(), "t") != LUA_OK) return lua_error(L);  // [loaded, chunk]
  lua_pushlightuserdata(L, const_cast<char*>(kLoading));
  lua_setfield(L, loaded, name);
  push_new_env(L, c);
  lua_setupvalue(L, -2, 1);  // the module's own _ENV
  lua_pushstring(L, name);
  lua_call(L, 1, 1);  // [loaded, result]
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    lua_pushboolean(L, 1);
  }
  lua_pushvalue(L, -1);
  lua_setfield(L, loaded, name);
  return 1;
}

constexpr std::uint64_t kParseInstructionsPerByte = 8;

// load(chunk [, chunkname [, mode [, env]]]): text only; env defaults to the scenario's _ENV.
int l_load(lua_State* L) {
  Context& c = context(L);
  const int top = lua_gettop(L);
  const char* mode = luaL_optstring(L, 3, "t");
  if (std::strcmp(mode, "t") != 0)
    return luaL_error(L, "load: only text chunks (mode \"t\") are allowed in scenarios");
  // A reader function would run inside the parser's own protected call, where the budget's
  // error and "not enough memory" come back as nil, msg: a loop in it could never be stopped.
  if (lua_type(L, 1) != LUA_TSTRING)
    return luaL_error(L, "load: only a string chunk is allowed in scenarios (not a %s: a reader "
                      "function would run outside the instruction budget)", luaL_typename(L, 1));
  // Parsing runs in C at about 40 ns a byte: charged first, so a chunk the budget cannot pay
  // for is not parsed (nor a loop of large ones).
  charge_budget(L, kParseInstructionsPerByte * static_cast<std::uint64_t>(lua_rawlen(L, 1)));
  const bool named = !lua_isnoneornil(L, 2);
  lua_pushvalue(L, lua_upvalueindex(1));  // the real load
  lua_pushvalue(L, 1);
  if (named)
    lua_pushvalue(L, 2);
  else
    lua_pushliteral(L, "=(load)");
  lua_pushliteral(L, "t");
  if (top >= 4)
    lua_pushvalue(L, 4);
  else
    lua_rawgeti(L, LUA_REGISTRYINDEX, c.env_ref);
  lua_call(L, 4, 2);
  return 2;
}

// string.rep with the result's size checked first: Lua's own loops n times even when the result
// is empty (string.rep("", 1 << 62) would never return), outside the instruction budget.
int l_rep(lua_State* L) {
  std::size_t length = 0, separator = 0;
  luaL_checklstring(L, 1, &length);
  const lua_Integer n = luaL_checkinteger(L, 2);
  luaL_optlstring(L, 3, "", &separator);
  if (n <= 0 || (length == 0 && (separator == 0 || n == 1))) {
    lua_pushliteral(L, "");
    return 1;
  }
  const double bytes = static_cast<double>(n) * static_cast<double>(length) +
                       static_cast<double>(n - 1) * static_cast<double>(separator);
  const double cap = static_cast<double>(context(L).options.memory_limit);
  if (bytes > cap) {  // as if the allocation had failed: the memory cap's error, which no pcall keeps
    lua_pushliteral(L, "not enough memory");
    return lua_error(L);
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

// table.move with its element count bounded: the copy loop runs in C, outside the budget.
constexpr lua_Integer kMaxMove = 1 << 22;
int l_move(lua_State* L) {
  const lua_Integer first = luaL_checkinteger(L, 2), last = luaL_checkinteger(L, 3);
  // The span in unsigned arithmetic: last - first may not fit a lua_Integer.
  const lua_Unsigned span = static_cast<lua_Unsigned>(last) - static_cast<lua_Unsigned>(first);
  if (last >= first && span >= static_cast<lua_Unsigned>(kMaxMove)) {
    char text[128];
    std::snprintf(text, sizeof text, "table.move: %.0f elements to move, at most %lld in a scenario",
                  static_cast<double>(span) + 1, static_cast<long long>(kMaxMove));
    return luaL_error(L, "%s", text);
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

// table.sort, and table.insert / table.remove at a position, move elements in C, where neither
// the count hook nor the interruption reaches (sorting 2e6 numbers took a second in one call;
// inserting at the front of 2e6 took 10 ms a call, a few instructions a pass): each call is
// charged first for the elements it may touch, so one the budget cannot pay never starts.
constexpr double kSortInstructionsPerCompare = 4;
int l_sort(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  const auto n = static_cast<double>(luaL_len(L, 1));
  if (n > 1) charge_budget(L, static_cast<std::uint64_t>(kSortInstructionsPerCompare * n * std::log2(n)));
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 0);
  return 0;
}

int l_shift(lua_State* L) {  // insert(t, pos, v) and remove(t, pos): up to #t elements moved
  const int positioned = lua_upvalueindex(2);
  if (lua_type(L, 1) == LUA_TTABLE && lua_gettop(L) >= static_cast<int>(lua_tointeger(L, positioned)))
    charge_budget(L, 2 * static_cast<std::uint64_t>(std::max<lua_Integer>(0, luaL_len(L, 1))));
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

// setmetatable without finalizers: Lua runs __gc with hooks off, so the budget cannot stop one
// (and one that loops would hang the interpreter's close, after the run).
int l_setmetatable(lua_State* L) {
  if (lua_type(L, 2) == LUA_TTABLE) {
    lua_pushliteral(L, "__gc");
    const bool finalizer = lua_rawget(L, 2) != LUA_TNIL;
    lua_pop(L, 1);
    if (finalizer)
      return luaL_error(L, "setmetatable: __gc finalizers are not allowed in scenarios (they "
                        "run outside the instruction budget)");
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

// Replaces table[name] (at idx) with `wrapper` closing over the original.
void wrap_field(lua_State* L, int idx, const char* name, lua_CFunction wrapper) {
  lua_getfield(L, idx, name);
  lua_pushcclosure(L, wrapper, 1);
  lua_setfield(L, idx, name);
}

int l_collectgarbage(lua_State* L) {
  const char* option = luaL_optstring(L, 1, "collect");
  if (std::strcmp(option, "count") != 0)
    return luaL_error(L, "collectgarbage: only collectgarbage(\"count\") is available in scenarios");
  const int kb = lua_gc(L, LUA_GCCOUNT);
  const int bytes = lua_gc(L, LUA_GCCOUNTB);
  lua_pushnumber(L, static_cast<lua_Number>(kb) + static_cast<lua_Number>(bytes) / 1024.0);
  return 1;
}

// math.random with the engine's generator on the script stream (same draws everywhere).
int l_random(lua_State* L) {
  Context& c = context(L);
  std::uint64_t bits = c.rng.next();
  lua_Integer low = 1, up = 0;
  switch (lua_gettop(L)) {
    case 0:
      lua_pushnumber(L, static_cast<lua_Number>(bits >> 11) * 0x1.0p-53);
      return 1;
    case 1:
      up = luaL_checkinteger(L, 1);
      break;
    case 2:
      low = luaL_checkinteger(L, 1);
      up = luaL_checkinteger(L, 2);
      break;
    default:
      return luaL_error(L, "wrong number of arguments to 'random'");
  }
  luaL_argcheck(L, low <= up, lua_gettop(L), "interval is empty");
  // Unbiased draw in [0, up - low] by rejection with the smallest covering mask (as Lua does).
  const std::uint64_t range = static_cast<std::uint64_t>(up) - static_cast<std::uint64_t>(low);
  if ((range & (range + 1)) == 0) {
    bits &= range;
  } else {
    std::uint64_t mask = range;
    for (int shift = 1; shift < 64; shift *= 2) mask |= mask >> shift;
    while ((bits &= mask) > range) bits = c.rng.next();
  }
  lua_pushinteger(L, static_cast<lua_Integer>(static_cast<std::uint64_t>(low) + bits));
  return 1;
}

int l_randomseed(lua_State* L) {
  Context& c = context(L);
  const std::uint64_t seed = lua_isnoneornil(L, 1)
                                 ? c.params.seed
                                 : static_cast<std::uint64_t>(luaL_checkinteger(L, 1));
  c.rng = engine::Rng(seed, engine::kScriptStream);
  return 0;
}

// Globals of a scenario may not replace API names (a typo like `at = 5` would break it).
int l_env_newindex(lua_State* L) {
  if (lua_type(L, 2) == LUA_TSTRING) {
    lua_pushvalue(L, 2);
    if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNIL)
      return luaL_error(L, "cannot assign to '%s': it is part of the scenario API (use a local or "
                        "another name)", lua_tostring(L, 2));
    lua_pop(L, 1);
  }
  lua_settop(L, 3);
  lua_rawset(L, 1);
  return 0;
}

int l_fatal(lua_State* L) {
  Context& c = context(L);
  if (!c.budget_exhausted) return 0;
  lua_pushstring(L, c.fatal_message);
  return 1;
}

int l_phase(lua_State* L) {
  lua_pushstring(L, context(L).phase == Phase::kSetup ? "setup" : "running");
  return 1;
}

int l_raw_say(lua_State* L) {
  std::size_t length = 0;
  const char* text = luaL_checklstring(L, 1, &length);
  Context& c = context(L);
  if (!guarded(c, [&] { c.say(std::string_view(text, length)); })) return raise(L, c);
  return 0;
}

// Copies the listed fields of the table at src into the table at dst.
void copy_fields(lua_State* L, int src, int dst, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    lua_getfield(L, src, name);
    lua_setfield(L, dst, name);
  }
}

// Opens a library and leaves a shallow copy of it (minus `except`) on the stack.
void push_library_copy(lua_State* L, const char* name, lua_CFunction open,
                       std::initializer_list<const char*> except) {
  luaL_requiref(L, name, open, 0);
  const int real = lua_gettop(L);
  lua_newtable(L);
  lua_pushnil(L);
  while (lua_next(L, real)) {
    lua_pushvalue(L, -2);
    lua_insert(L, -2);
    lua_rawset(L, -4);
  }
  for (const char* field : except) {
    lua_pushnil(L);
    lua_setfield(L, -2, field);
  }
  lua_remove(L, real);
}

int l_setup(lua_State* L) {
  Context& c = context(L);
  lua_newtable(L);
  c.loaded_ref = luaL_ref(L, LUA_REGISTRYINDEX);
  c.worker = lua_newthread(L);
  c.worker_ref = luaL_ref(L, LUA_REGISTRYINDEX);

  lua_newtable(L);  // base: every global a scenario can see
  const int base = lua_gettop(L);
  luaL_requiref(L, LUA_GNAME, luaopen_base, 0);
  const int g = lua_gettop(L);
  copy_fields(L, g, base,
              {"assert", "error", "getmetatable", "ipairs", "next", "rawequal", "rawget", "rawlen",
               "rawset", "select", "setmetatable", "tonumber", "tostring", "type", "_VERSION"});
  lua_getfield(L, g, "load");
  lua_pushcclosure(L, l_load, 1);
  lua_setfield(L, base, "load");
  wrap_field(L, base, "setmetatable", l_setmetatable);
  lua_pushcfunction(L, l_collectgarbage);
  lua_setfield(L, base, "collectgarbage");
  lua_pushcfunction(L, l_require);
  lua_setfield(L, base, "require");
  lua_pop(L, 1);  // the real base library stays reachable only from the prelude

  // string: no dump, neither in the copy nor in the table strings index; metatable locked.
  luaL_requiref(L, LUA_STRLIBNAME, luaopen_string, 0);
  lua_pushnil(L);
  lua_setfield(L, -2, "dump");
  wrap_field(L, lua_gettop(L), "rep", l_rep);  // the strings' methods: ("x"):rep(n)
  replace_pattern_functions(L, -1);             // ("x"):find(p) too
  lua_pop(L, 1);
  lua_pushliteral(L, "");
  lua_getmetatable(L, -1);
  lua_pushliteral(L, "locked");
  lua_setfield(L, -2, "__metatable");
  lua_pop(L, 2);
  push_library_copy(L, LUA_STRLIBNAME, luaopen_string, {"dump"});  // rep, find ...: replaced above
  lua_setfield(L, base, "string");
  push_library_copy(L, LUA_TABLIBNAME, luaopen_table, {});
  wrap_field(L, lua_gettop(L), "move", l_move);
  wrap_field(L, lua_gettop(L), "sort", l_sort);
  for (const auto& [name, positioned] : {std::pair{"insert", 3}, std::pair{"remove", 2}}) {
    lua_getfield(L, -1, name);
    lua_pushinteger(L, positioned);  // the argument count that names a position
    lua_pushcclosure(L, l_shift, 2);
    lua_setfield(L, -2, name);
  }
  lua_setfield(L, base, "table");
  push_library_copy(L, LUA_MATHLIBNAME, luaopen_math, {});
  lua_pushcfunction(L, l_random);
  lua_setfield(L, -2, "random");
  lua_pushcfunction(L, l_randomseed);
  lua_setfield(L, -2, "randomseed");
  lua_setfield(L, base, "math");
  push_library_copy(L, LUA_UTF8LIBNAME, luaopen_utf8, {});
  lua_setfield(L, base, "utf8");
  push_library_copy(L, LUA_COLIBNAME, luaopen_coroutine, {});
  lua_setfield(L, base, "coroutine");

  open_setup_api(L, base);
  open_schedule_api(L, base);
  open_state_api(L, base);
  open_control_api(L, base);
  open_sweep_api(L, base);
  open_session_api(L, base);
  open_intervene_api(L, base);
  lua_pushvalue(L, base);
  c.base_ref = luaL_ref(L, LUA_REGISTRYINDEX);

  // The prelude (trusted Lua) completes the API: say, print, pairs, pcall, hyetograph ...
  if (luaL_loadbufferx(L, kPrelude, std::strlen(kPrelude), "=[rainslide]", "t") != LUA_OK)
    return lua_error(L);
  lua_pushvalue(L, base);
  lua_newtable(L);  // raw: internals the prelude needs
  lua_pushcfunction(L, l_raw_say);
  lua_setfield(L, -2, "say");
  lua_pushcfunction(L, l_fatal);
  lua_setfield(L, -2, "fatal");
  lua_pushcfunction(L, l_phase);
  lua_setfield(L, -2, "phase");
  lua_pushcfunction(L, l_fields);
  lua_setfield(L, -2, "fields");
  lua_call(L, 2, 1);
  c.format_ref = luaL_ref(L, LUA_REGISTRYINDEX);

  push_new_env(L, c);
  c.env_ref = luaL_ref(L, LUA_REGISTRYINDEX);
  return 0;
}

}  // namespace

void arm_budget(Context& c, lua_State* thread) {
  c.budget_left = c.options.instruction_budget;
  c.budget_exhausted = false;
  c.interrupted = false;
  const auto interval = static_cast<int>(std::min<std::uint64_t>(
      kHookInterval, std::max<std::uint64_t>(1, c.options.instruction_budget)));
  lua_sethook(thread, count_hook, LUA_MASKCOUNT, interval);
}

void charge_budget(lua_State* L, std::uint64_t instructions) {
  Context& c = context(L);
  if (!c.budget_exhausted) {
    if (spend(c, instructions)) return;
    lua_Debug ar;
    const char* file = nullptr;
    int line = 0;
    locate(L, 1, &ar, file, line);
    set_fatal_message(c, file, line, "instructions, counting library calls by their work,");
  }
  raise_fatal(L, c);
}

void push_new_env(lua_State* L, Context& c) {
  lua_newtable(L);
  lua_newtable(L);
  lua_rawgeti(L, LUA_REGISTRYINDEX, c.base_ref);
  lua_setfield(L, -2, "__index");
  lua_rawgeti(L, LUA_REGISTRYINDEX, c.base_ref);
  lua_pushcclosure(L, l_env_newindex, 1);
  lua_setfield(L, -2, "__newindex");
  lua_pushliteral(L, "locked");
  lua_setfield(L, -2, "__metatable");
  lua_setmetatable(L, -2);
  lua_pushliteral(L, "_G");
  lua_pushvalue(L, -2);
  lua_rawset(L, -3);
}

void open_sandbox(Context& c) {
  c.memory.limit = c.options.memory_limit;
  lua_State* L = lua_newstate(limited_alloc, &c);
  if (!L)
    throw ScriptError("cannot create the Lua interpreter (memory_limit too small?)",
                      c.display_name(), 0, "");
  *static_cast<Context**>(lua_getextraspace(L)) = &c;
  c.L = L;
  lua_atpanic(L, panic);
  arm_budget(c, L);
  lua_pushcfunction(L, l_setup);
  if (lua_pcall(L, 0, 0, 0) != LUA_OK) {
    std::string message = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "setup failed";
    lua_pop(L, 1);
    throw ScriptError("cannot set up the scenario sandbox: " + message, c.display_name(), 0, "");
  }
}

}  // namespace rainslide::script
