// sweep{} of a sweep file, and the table its summary(run) function receives.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "script/bindings.hpp"

namespace rainslide::script {
namespace {

std::string text_of(lua_State* L, int idx, const std::string& what) {
  if (lua_type(L, idx) == LUA_TSTRING) return lua_tostring(L, idx);
  if (lua_type(L, idx) == LUA_TNUMBER) {
    char text[40];
    if (lua_isinteger(L, idx)) std::snprintf(text, sizeof text, "%lld", static_cast<long long>(lua_tointeger(L, idx)));
    else std::snprintf(text, sizeof text, "%.17g", lua_tonumber(L, idx));
    return text;
  }
  if (lua_type(L, idx) == LUA_TBOOLEAN) return lua_toboolean(L, idx) ? "true" : "false";
  throw std::invalid_argument("sweep{}: " + what + " must be a number, a string or a boolean, got a " +
                              luaL_typename(L, idx));
}

// Reads sweep{ scenario, vary, seeds, horizon, set, reading, summary } at stack index 1.
void read_sweep(lua_State* L, Context& c) {
  SweepSpec spec;
  static const char* const kKeys[] = {"scenario", "vary", "seeds", "horizon", "set", "reading", "summary"};
  lua_pushnil(L);
  while (lua_next(L, 1) != 0) {
    if (lua_type(L, -2) != LUA_TSTRING)
      throw std::invalid_argument("sweep{}: keys are names (scenario, vary, seeds, horizon, set, reading, summary)");
    const std::string key = lua_tostring(L, -2);
    if (std::find_if(std::begin(kKeys), std::end(kKeys), [&](const char* k) { return key == k; }) == std::end(kKeys))
      throw std::invalid_argument("sweep{}: unknown key '" + key +
                                  "' (keys: scenario, vary, seeds, horizon, set, reading, summary)");
    if (key == "scenario") {
      if (lua_type(L, -1) != LUA_TSTRING) throw std::invalid_argument("sweep{}: scenario must be a preset name or a file name");
      spec.scenario = lua_tostring(L, -1);
    } else if (key == "vary") {
      if (lua_type(L, -1) != LUA_TTABLE)
        throw std::invalid_argument("sweep{}: vary must be a list such as { \"slope_angle=35:45:5\" }");
      const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L, -1));
      for (lua_Integer k = 1; k <= n; ++k) {
        lua_rawgeti(L, -1, k);
        if (lua_type(L, -1) != LUA_TSTRING)
          throw std::invalid_argument("sweep{}: vary[" + std::to_string(k) + "] must be a string like \"cohesion=0.01,0.012\"");
        spec.vary.emplace_back(lua_tostring(L, -1));
        lua_pop(L, 1);
      }
    } else if (key == "seeds") {
      spec.seeds = text_of(L, -1, "seeds");
    } else if (key == "horizon") {
      if (lua_type(L, -1) != LUA_TNUMBER || !(lua_tonumber(L, -1) > 0) || !std::isfinite(lua_tonumber(L, -1)))
        throw std::invalid_argument("sweep{}: horizon must be a number > 0");
      spec.horizon = lua_tonumber(L, -1);
    } else if (key == "set") {
      if (lua_type(L, -1) != LUA_TTABLE) throw std::invalid_argument("sweep{}: set must be a table { name = value }");
      lua_pushnil(L);
      while (lua_next(L, -2) != 0) {
        if (lua_type(L, -2) != LUA_TSTRING) throw std::invalid_argument("sweep{}: set's keys are parameter names");
        const std::string name = lua_tostring(L, -2);
        spec.sets.push_back(name + "=" + text_of(L, -1, "set." + name));
        lua_pop(L, 1);
      }
      std::sort(spec.sets.begin(), spec.sets.end());  // pairs come in no order: sort them
    } else if (key == "reading") {
      if (lua_type(L, -1) != LUA_TSTRING) throw std::invalid_argument("sweep{}: reading must be a name");
      spec.reading = lua_tostring(L, -1);
    } else if (key == "summary") {
      if (lua_type(L, -1) != LUA_TFUNCTION) throw std::invalid_argument("sweep{}: summary must be a function(run)");
      lua_pushvalue(L, -1);
      c.sweep_summary_ref = luaL_ref(L, LUA_REGISTRYINDEX);
      spec.has_summary = true;
    }
    lua_pop(L, 1);
  }
  if (spec.scenario.empty()) throw std::invalid_argument("sweep{}: scenario is required (a preset or a file)");
  c.sweep = std::move(spec);
}

int l_sweep(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  Context& c = context(L);
  if (c.phase != Phase::kSetup || c.sweep) {
    c.fail("sweep{} belongs once at the top of a sweep file");
    return raise(L, c);
  }
  if (!guarded(c, [&] { read_sweep(L, c); })) return raise(L, c);
  return 0;
}

void set_number(lua_State* L, const char* name, double value) {
  lua_pushnumber(L, value);
  lua_setfield(L, -2, name);
}

void push_pairs(lua_State* L, const std::vector<std::pair<std::string, double>>& pairs) {
  lua_createtable(L, 0, static_cast<int>(std::min<std::size_t>(pairs.size(), 1u << 16)));
  for (const auto& [k, v] : pairs) {
    lua_pushnumber(L, v);
    lua_setfield(L, -2, k.c_str());
  }
}

void push_numbers(lua_State* L, const std::vector<double>& values) {
  lua_createtable(L, static_cast<int>(std::min<std::size_t>(values.size(), 1u << 24)), 0);
  for (std::size_t k = 0; k < values.size(); ++k) {
    lua_pushnumber(L, values[k]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
}

}  // namespace

void push_run_digest(lua_State* L, Context&, const RunDigest& run) {
  lua_createtable(L, 0, 8);
  push_pairs(L, run.figures);
  lua_setfield(L, -2, "figures");
  push_pairs(L, run.params);
  lua_setfield(L, -2, "params");
  push_pairs(L, run.final);
  lua_setfield(L, -2, "final");
  lua_createtable(L, static_cast<int>(std::min<std::size_t>(run.events.size(), 1u << 20)), 0);
  for (std::size_t k = 0; k < run.events.size(); ++k) {
    push_event(L, run.events[k]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  lua_setfield(L, -2, "events");
  lua_createtable(L, static_cast<int>(std::min<std::size_t>(run.triggers.size(), 1u << 20)), 0);
  for (std::size_t k = 0; k < run.triggers.size(); ++k) {
    const auto& t = run.triggers[k];
    lua_createtable(L, 0, 6);
    set_number(L, "t", t.rain_time);
    set_number(L, "dynamics_time", t.dynamics_time);
    set_number(L, "particle", t.particle);
    set_number(L, "event", static_cast<double>(t.event));
    set_number(L, "x", t.x);
    set_number(L, "y", t.y);
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  lua_setfield(L, -2, "triggers");
  push_numbers(L, run.x);
  lua_setfield(L, -2, "x");
  push_numbers(L, run.y);
  lua_setfield(L, -2, "y");
  push_numbers(L, run.x0);
  lua_setfield(L, -2, "x0");
  push_numbers(L, run.y0);
  lua_setfield(L, -2, "y0");
}

int read_summary(lua_State* L, Context& c, std::vector<std::pair<std::string, double>>& figures) {
  if (lua_type(L, -1) != LUA_TTABLE) {
    c.fail(std::string("summary(run) must return a table { name = number }, got a ") + luaL_typename(L, -1));
    return raise(L, c);
  }
  lua_pushnil(L);
  while (lua_next(L, -2) != 0) {
    if (lua_type(L, -2) != LUA_TSTRING || lua_type(L, -1) != LUA_TNUMBER) {
      c.fail("summary(run): every entry must be name = number (a figure per run)");
      return raise(L, c);
    }
    const char* name = lua_tostring(L, -2);
    const double value = lua_tonumber(L, -1);
    if (!guarded(c, [&] { figures.emplace_back(name, value); })) return raise(L, c);
    lua_pop(L, 1);
  }
  return 0;
}

void open_sweep_api(lua_State* L, int base) {
  static const luaL_Reg functions[] = {{"sweep", l_sweep}, {nullptr, nullptr}};
  lua_pushvalue(L, base);
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
}

}  // namespace rainslide::script
