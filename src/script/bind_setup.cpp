// Lua bindings for the top of a scenario: scenario{}, set{}, param(), rain().
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/param_table.hpp"
#include "script/bindings.hpp"

namespace rainslide::script {
namespace {

// A Lua value copied out of the stack (so it can be checked after sorting the keys).
struct Value {
  int type = LUA_TNIL;
  double number = 0;
  bool boolean = false;
  std::string text;
};

// Reads the string-keyed entries of the table at idx, sorted by key (pairs order is not
// reproducible). Uses only non-raising Lua calls; throws on a non-string key.
std::vector<std::pair<std::string, Value>> read_table(lua_State* L, int idx, const char* what) {
  std::vector<std::pair<std::string, Value>> entries;
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    if (lua_type(L, -2) != LUA_TSTRING) {
      const std::string type = lua_typename(L, lua_type(L, -2));
      lua_pop(L, 2);
      throw std::invalid_argument(std::string(what) + ": keys must be names (write " + what +
                                  "{ name = value }), got a " + type + " key");
    }
    Value value;
    value.type = lua_type(L, -1);
    if (value.type == LUA_TNUMBER) value.number = lua_tonumber(L, -1);
    if (value.type == LUA_TBOOLEAN) value.boolean = lua_toboolean(L, -1);
    if (value.type == LUA_TSTRING) value.text = lua_tostring(L, -1);
    entries.emplace_back(lua_tostring(L, -2), std::move(value));
    lua_pop(L, 1);
  }
  std::sort(entries.begin(), entries.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  return entries;
}

std::string describe(const Value& v) {
  switch (v.type) {
    case LUA_TSTRING: return "the string \"" + v.text + "\"";
    case LUA_TNUMBER: return "the number " + engine::param_to_string(v.number);
    case LUA_TBOOLEAN: return v.boolean ? "true" : "false";
    default: return "a value of another type";
  }
}

engine::ParamValue to_param_value(const std::string& key, const Value& v,
                                  const engine::ParamInfo& info) {
  switch (info.kind) {
    case engine::ParamKind::kBool:
      if (v.type == LUA_TBOOLEAN) return v.boolean;
      throw std::invalid_argument("set{}: " + key + " must be true or false, got " + describe(v));
    case engine::ParamKind::kChoice: {
      if (v.type == LUA_TSTRING) return v.text;
      std::string list;
      for (auto choice : info.choices) list += (list.empty() ? "\"" : ", \"") + std::string(choice) + "\"";
      throw std::invalid_argument("set{}: " + key + " must be one of " + list + ", got " +
                                  describe(v));
    }
    default:
      if (v.type == LUA_TNUMBER) return v.number;
      throw std::invalid_argument("set{}: " + key + " must be a number, got " + describe(v));
  }
}

const engine::ParamInfo& known_param(const std::string& key, const char* what) {
  const engine::ParamInfo* info = engine::find_param(key);
  if (!info)
    throw std::invalid_argument(std::string(what) + ": unknown parameter '" + key +
                                "' (did you mean '" + engine::nearest_param(key) + "'?)");
  return *info;
}

void add_rain_stop(Context& c, double time) {
  Timer timer;
  timer.next = time;
  timer.site = {c.display_name(), 0};
  c.timers.push_back(timer);  // ref LUA_NOREF: the built-in "rain(0)" of a preset
}

void apply_scenario(lua_State* L, Context& c) {
  static const std::vector<std::string_view> kKeys = {"name", "preset", "reading", "horizon",
                                                      "seed"};
  const auto entries = read_table(L, 1, "scenario");
  for (const auto& [key, value] : entries) {
    if (std::find(kKeys.begin(), kKeys.end(), key) != kKeys.end()) continue;
    if (engine::find_param(key))
      throw std::invalid_argument("scenario{}: '" + key + "' is a parameter: set it with set{ " +
                                  key + " = ... }");
    throw std::invalid_argument("scenario{}: unknown key '" + key + "' (did you mean '" +
                                nearest(key, kKeys) + "'? keys: name, preset, reading, horizon, seed)");
  }
  auto find = [&](std::string_view key) -> const Value* {
    for (const auto& [k, v] : entries)
      if (k == key) return &v;
    return nullptr;
  };
  const Value* reading = find("reading");
  if (reading) {
    if (reading->type != LUA_TSTRING)
      throw std::invalid_argument("scenario{}: reading must be a name such as \"paper\", got " +
                                  describe(*reading));
    if (c.set_called)
      throw std::invalid_argument("scenario{}: reading = \"" + reading->text +
                                  "\" must come before set{} (it would undo those settings)");
    engine::Params check;
    engine::apply_reading(check, reading->text);  // throws for an unknown one, listing them
    if (c.options.reading.empty()) c.reading = reading->text;  // the command line's wins
  }
  const Value* preset = find("preset");
  if (preset) {
    if (preset->type != LUA_TSTRING)
      throw std::invalid_argument("scenario{}: preset must be a name such as \"sim1\", got " +
                                  describe(*preset));
    if (c.set_called)
      throw std::invalid_argument("scenario{}: preset = \"" + preset->text +
                                  "\" must come before set{} (it would undo those settings)");
  }
  if (preset || reading) {
    const std::string name = preset ? preset->text : c.preset;
    c.params = engine::preset(name, c.reading);
    c.preset = name;
    if (c.options.seed) c.params.seed = *c.options.seed;
    const double stop = engine::preset_rain_stop_time(name);
    if (preset && stop >= 0) add_rain_stop(c, stop);
  }
  if (const Value* name = find("name")) {
    if (name->type != LUA_TSTRING || name->text.empty())
      throw std::invalid_argument("scenario{}: name must be a non-empty string, got " +
                                  describe(*name));
    c.name = name->text;
  }
  if (const Value* horizon = find("horizon")) {
    if (horizon->type != LUA_TNUMBER || !(horizon->number > 0) || !std::isfinite(horizon->number))
      throw std::invalid_argument("scenario{}: horizon must be a time > 0 (rain clock), got " +
                                  describe(*horizon));
    if (horizon->number > 1e6)  // as --until: 300 times the paper's 3000
      throw std::invalid_argument("scenario{}: horizon = " + engine::param_to_string(horizon->number) +
                                  " is longer than the longest horizon, 1e6 (as --until)");
    c.until = horizon->number;
  }
  if (const Value* seed = find("seed")) {
    if (seed->type != LUA_TNUMBER)
      throw std::invalid_argument("scenario{}: seed must be a whole number, got " + describe(*seed));
    engine::Params next = c.params;
    engine::set_param(next, "seed", seed->number);
    if (!c.options.seed) c.params.seed = next.seed;  // the command line's seed wins
  }
  c.rng = engine::Rng(c.params.seed, engine::kScriptStream);
}

int l_scenario(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  Context& c = context(L);
  if (c.phase != Phase::kSetup) {
    c.fail("scenario{} belongs at the top of the scenario file, not in a callback");
    return raise(L, c);
  }
  if (c.scenario_called) {
    c.fail("scenario{} may be called only once");
    return raise(L, c);
  }
  if (!guarded(c, [&] { apply_scenario(L, c); })) return raise(L, c);
  c.scenario_called = true;
  return 0;
}

// Applies the entries; at the top level to c.params, during a run through the engine.
void apply_set(lua_State* L, Context& c) {
  const auto entries = read_table(L, 1, "set");
  std::vector<std::pair<std::string, engine::ParamValue>> values;
  for (const auto& [key, value] : entries) {
    const engine::ParamInfo& info = known_param(key, "set{}");
    if (c.phase == Phase::kRunning && !info.runtime)
      throw std::invalid_argument("set{}: " + key +
                                  " cannot change during a run (set it at the top of the file)");
    values.emplace_back(key, to_param_value(key, value, info));
  }
  engine::Params next = c.phase == Phase::kSetup ? c.params : c.sim->params();
  for (const auto& [key, value] : values) {
    if (key == "seed" && c.options.seed) continue;  // the command line's seed wins
    try {
      engine::set_param(next, key, value);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("set{}: ") + e.what());
    }
  }
  try {
    engine::validate(next);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("set{}: ") + e.what());
  }
  if (c.phase == Phase::kSetup) {
    c.params = next;
    if (!c.options.seed) c.rng = engine::Rng(c.params.seed, engine::kScriptStream);
    return;
  }
  // The engine validates each change alone; the combination is valid, so some order works
  // (e.g. lower the dry friction after the wet one). Try until nothing is left.
  while (!values.empty()) {
    std::string first_failure;
    std::size_t before = values.size();
    for (auto it = values.begin(); it != values.end();) {
      try {
        c.sim->apply(engine::SetParam{it->first, it->second});
        it = values.erase(it);
      } catch (const std::invalid_argument& e) {
        if (first_failure.empty()) first_failure = e.what();
        ++it;
      }
    }
    if (values.size() == before) throw std::invalid_argument("set{}: " + first_failure);
  }
}

int l_set(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  Context& c = context(L);
  if (c.phase == Phase::kRunning) require_simulation(L, c, "set{}");
  if (!guarded(c, [&] { apply_set(L, c); })) return raise(L, c);
  if (c.phase == Phase::kSetup) c.set_called = true;
  return 0;
}

int l_param(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  Context& c = context(L);
  if (c.phase == Phase::kRunning) require_simulation(L, c, "param()");
  int type = LUA_TNIL;
  double number = 0;
  bool boolean = false;
  const char* text = nullptr;
  std::size_t length = 0;
  const bool ok = guarded(c, [&] {
    const engine::ParamInfo& info = known_param(name, "param()");
    const engine::Params& params = c.phase == Phase::kSetup ? c.params : c.sim->params();
    const engine::ParamValue value = engine::get_param(params, name);
    if (const auto* r = std::get_if<double>(&value)) {
      type = LUA_TNUMBER;
      number = *r;
    } else if (const auto* b = std::get_if<bool>(&value)) {
      type = LUA_TBOOLEAN;
      boolean = *b;
    } else {
      const auto& s = std::get<std::string>(value);
      for (auto choice : info.choices)
        if (choice == s) {
          type = LUA_TSTRING;
          text = choice.data();  // static storage of the parameter table
          length = choice.size();
        }
    }
  });
  if (!ok) return raise(L, c);
  if (type == LUA_TNUMBER) lua_pushnumber(L, number);
  else if (type == LUA_TBOOLEAN) lua_pushboolean(L, boolean);
  else if (type == LUA_TSTRING) lua_pushlstring(L, text, length);
  else lua_pushnil(L);
  return 1;
}

int l_rain(lua_State* L) {
  const double intensity = luaL_checknumber(L, 1);
  Context& c = context(L);
  if (c.phase == Phase::kRunning) require_simulation(L, c, "rain()");
  const bool ok = guarded(c, [&] {
    try {
      if (c.phase == Phase::kSetup) {
        engine::Params next = c.params;
        next.rain_intensity = intensity;
        engine::validate(next);
        c.params = next;
      } else {
        c.sim->apply(engine::SetRainIntensity{intensity});
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("rain(): ") + e.what());
    }
  });
  if (!ok) return raise(L, c);
  return 0;
}

}  // namespace

void require_simulation(lua_State* L, Context& c, const char* what) {
  if (c.sim) return;
  luaL_error(L, "%s: the run has not started yet (use it in on_start or a callback)", what);
}

void open_setup_api(lua_State* L, int base) {
  static const luaL_Reg functions[] = {{"scenario", l_scenario},
                                       {"set", l_set},
                                       {"param", l_param},
                                       {"rain", l_rain},
                                       {nullptr, nullptr}};
  lua_pushvalue(L, base);
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
}

}  // namespace rainslide::script
