// Lua bindings that read the run: clock, state, particle(id), events(), triggers(), analytic.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "engine/analytic.hpp"
#include "engine/param_table.hpp"
#include "script/bindings.hpp"

namespace rainslide::script {
namespace {

int l_readonly(lua_State* L) {
  return luaL_error(L, "%s is read-only (cannot set '%s')", lua_tostring(L, lua_upvalueindex(1)),
                    luaL_tolstring(L, 2, nullptr));
}

int l_object_name(lua_State* L) {
  lua_pushvalue(L, lua_upvalueindex(1));
  return 1;
}

// Field tables: name -> reader of the attached simulation.
struct Field {
  const char* name;
  double (*read)(const engine::Simulation& sim);
  bool integer = false;  // a count: pushed as a Lua integer
};

const Field kClockFields[] = {
    {"rain", [](const engine::Simulation& s) { return s.observables().rain_time; }},
    {"dynamics", [](const engine::Simulation& s) { return s.observables().dynamics_time; }},
    {"step", [](const engine::Simulation& s) { return static_cast<double>(s.observables().step); }, true},
    {"dt", [](const engine::Simulation& s) { return s.params().dt; }},
};

const Field kStateFields[] = {
    {"kinetic_energy", [](const engine::Simulation& s) { return s.observables().kinetic_energy; }},
    {"moving", [](const engine::Simulation& s) { return double(s.observables().moving); }, true},
    {"triggered", [](const engine::Simulation& s) { return double(s.observables().triggered); }, true},
    {"left", [](const engine::Simulation& s) { return double(s.observables().left); }, true},
    {"on_slope", [](const engine::Simulation& s) { return double(s.observables().on_slope); }, true},
    {"removed", [](const engine::Simulation& s) { return double(s.observables().removed); }, true},
    {"particles", [](const engine::Simulation& s) { return double(s.particles().size()); }, true},
    {"events", [](const engine::Simulation& s) { return double(s.events().size()); }, true},
    {"mean_speed", [](const engine::Simulation& s) { return s.observables().mean_speed_moving; }},
    {"total_water", [](const engine::Simulation& s) { return s.observables().total_water; }},
    {"runoff", [](const engine::Simulation& s) { return s.observables().runoff; }},
    {"mean_static_friction",
     [](const engine::Simulation& s) { return s.slope_state().mean_static_friction; }},
    {"mean_dynamic_friction",
     [](const engine::Simulation& s) { return s.slope_state().mean_dynamic_friction; }},
    {"mean_saturation", [](const engine::Simulation& s) { return s.slope_state().mean_saturation; }},
    {"mean_pore_pressure_ratio",
     [](const engine::Simulation& s) { return s.slope_state().mean_pore_pressure_ratio; }},
    {"max_pore_pressure_ratio",
     [](const engine::Simulation& s) { return s.slope_state().max_pore_pressure_ratio; }},
    {"min_factor_of_safety",
     [](const engine::Simulation& s) { return s.slope_state().min_factor_of_safety; }},
    {"mean_factor_of_safety",
     [](const engine::Simulation& s) { return s.slope_state().mean_factor_of_safety; }},
    {"below_one", [](const engine::Simulation& s) { return double(s.slope_state().below_one); }, true},
    {"static_friction", [](const engine::Simulation& s) { return s.static_friction(); }},
    {"dynamic_friction", [](const engine::Simulation& s) { return s.dynamic_friction(); }},
    {"rain_intensity", [](const engine::Simulation& s) { return s.observables().rain_intensity; }},
    {"wetting", [](const engine::Simulation& s) { return s.observables().wetting; }},
    {"substeps", [](const engine::Simulation& s) { return double(s.observables().substeps); }, true},
    {"potential_energy", [](const engine::Simulation& s) { return s.potential_energy(); }},
};

template <std::size_t N>
int read_field(lua_State* L, const Field (&fields)[N], const char* object) {
  const char* key = luaL_checkstring(L, 2);
  Context& c = context(L);
  for (const Field& field : fields) {
    if (std::strcmp(field.name, key) != 0) continue;
    if (!c.sim)
      return luaL_error(L, "%s.%s: the run has not started yet (read it in on_start or a callback)",
                        object, key);
    const double value = field.read(*c.sim);
    if (field.integer)
      lua_pushinteger(L, static_cast<lua_Integer>(value));
    else
      lua_pushnumber(L, value);
    return 1;
  }
  guarded(c, [&] {
    std::vector<std::string_view> names;
    for (const Field& field : fields) names.emplace_back(field.name);
    c.fail(std::string(object) + " has no field '" + key + "' (did you mean '" +
           nearest(key, names) + "'?)");
  });
  return raise(L, c);
}

int l_clock_index(lua_State* L) { return read_field(L, kClockFields, "clock"); }

// Every field as a list of {name, value} pairs, in the table's order.
template <std::size_t N>
int push_fields(lua_State* L, const Field (&fields)[N], const char* object) {
  Context& c = context(L);
  if (!c.sim) return luaL_error(L, "%s: the run has not started yet", object);
  lua_createtable(L, static_cast<int>(N), 0);
  for (std::size_t k = 0; k < N; ++k) {
    lua_createtable(L, 2, 0);
    lua_pushstring(L, fields[k].name);
    lua_rawseti(L, -2, 1);
    const double value = fields[k].read(*c.sim);
    if (fields[k].integer)
      lua_pushinteger(L, static_cast<lua_Integer>(value));
    else
      lua_pushnumber(L, value);
    lua_rawseti(L, -2, 2);
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  return 1;
}
int l_state_index(lua_State* L) { return read_field(L, kStateFields, "state"); }

void set_number(lua_State* L, const char* key, double value) {
  lua_pushnumber(L, value);
  lua_setfield(L, -2, key);
}
void set_integer(lua_State* L, const char* key, lua_Integer value) {
  lua_pushinteger(L, value);
  lua_setfield(L, -2, key);
}
void set_boolean(lua_State* L, const char* key, bool value) {
  lua_pushboolean(L, value);
  lua_setfield(L, -2, key);
}

int l_particle(lua_State* L) {
  const lua_Integer id = luaL_checkinteger(L, 1);
  Context& c = context(L);
  require_simulation(L, c, "particle()");
  const engine::Simulation& sim = *c.sim;
  const engine::Particles& p = sim.particles();
  if (id < 0 || id >= p.size())
    return luaL_error(L, "particle(%d): ids run from 0 to %d", static_cast<int>(id), p.size() - 1);
  const int i = static_cast<int>(id);
  lua_createtable(L, 0, 16);
  set_integer(L, "id", id);
  set_number(L, "x", p.x[i]);
  set_number(L, "y", p.y[i]);
  set_number(L, "vx", p.vx[i]);
  set_number(L, "vy", p.vy[i]);
  set_number(L, "speed", std::hypot(p.vx[i], p.vy[i]));
  set_number(L, "mass", p.dry_mass[i]);
  set_number(L, "water", p.water[i]);
  set_number(L, "total_mass", p.dry_mass[i] + p.water[i]);
  const auto status = p.status[i];
  lua_pushstring(L, status == engine::ParticleStatus::kResting  ? "resting"
                    : status == engine::ParticleStatus::kMoving ? "moving"
                                                                : "left");
  lua_setfield(L, -2, "status");
  set_boolean(L, "moving", status == engine::ParticleStatus::kMoving);
  set_boolean(L, "left", status == engine::ParticleStatus::kLeft);
  set_number(L, "saturation", sim.saturation_at(i));
  set_number(L, "pore_pressure_ratio", p.pore_pressure_ratio[i]);
  if (status != engine::ParticleStatus::kLeft) {
    set_number(L, "factor_of_safety", sim.factor_of_safety(i));
    set_number(L, "infinite_slope_factor_of_safety", sim.infinite_slope_factor_of_safety(i));
    set_number(L, "static_friction", sim.static_friction_at(i));
    set_number(L, "cohesion", sim.cohesion_at(i));
  }
  set_integer(L, "last_event", static_cast<lua_Integer>(p.last_event[i]));
  return 1;
}

int l_events(lua_State* L) {
  Context& c = context(L);
  require_simulation(L, c, "events()");
  const auto& events = c.sim->events();
  lua_createtable(L, static_cast<int>(std::min<std::size_t>(events.size(), 1u << 20)), 0);
  for (std::size_t k = 0; k < events.size(); ++k) {
    push_event(L, events[k]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  return 1;
}

int l_last_event(lua_State* L) {
  Context& c = context(L);
  require_simulation(L, c, "last_event()");
  const auto& events = c.sim->events();
  if (events.empty()) {
    lua_pushnil(L);
    return 1;
  }
  push_event(L, events.back());
  return 1;
}

int l_triggers(lua_State* L) {
  Context& c = context(L);
  require_simulation(L, c, "triggers()");
  const auto& triggers = c.sim->triggers();
  lua_createtable(L, static_cast<int>(std::min<std::size_t>(triggers.size(), 1u << 20)), 0);
  for (std::size_t k = 0; k < triggers.size(); ++k) {
    const engine::TriggerRecord& t = triggers[k];
    lua_createtable(L, 0, 6);
    set_integer(L, "particle", t.particle);
    set_number(L, "rain_time", t.rain_time);
    set_number(L, "dynamics_time", t.dynamics_time);
    set_integer(L, "event", t.event);
    set_number(L, "x", t.x);
    set_number(L, "y", t.y);
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  return 1;
}

// analytic.trigger_time{ slope_angle = 40, ... }: Eq. 18; missing keys from the current
// parameters (mass = dry mass, so the water of rain is not included).
int l_trigger_time(lua_State* L) {
  if (lua_type(L, 1) == LUA_TUSERDATA) lua_remove(L, 1);  // analytic:trigger_time{...}
  if (!lua_isnoneornil(L, 1)) luaL_checktype(L, 1, LUA_TTABLE);
  Context& c = context(L);
  const engine::Params& p = c.sim ? c.sim->params() : c.params;
  static const char* const kKeys[] = {"slope_angle", "mass", "gravity", "cohesion",
                                      "static_friction_dry", "static_friction_wet",
                                      "lubrication_rate"};
  double values[7] = {p.slope_angle, p.mass, p.gravity, p.cohesion,
                      p.static_friction_dry, p.static_friction_wet, p.lubrication_rate};
  if (lua_istable(L, 1)) {
    lua_pushnil(L);
    while (lua_next(L, 1)) {
      int found = -1;
      if (lua_type(L, -2) == LUA_TSTRING)
        for (int k = 0; k < 7; ++k)
          if (std::strcmp(kKeys[k], lua_tostring(L, -2)) == 0) found = k;
      if (found < 0) {
        const char* key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?";
        guarded(c, [&] {
          c.fail(std::string("analytic.trigger_time: unknown key '") + key + "' (did you mean '" +
                 nearest(key, {kKeys, kKeys + 7}) + "'?)");
        });
        return raise(L, c);
      }
      if (lua_type(L, -1) != LUA_TNUMBER)
        return luaL_error(L, "analytic.trigger_time: %s must be a number", kKeys[found]);
      values[found] = lua_tonumber(L, -1);
      lua_pop(L, 1);
    }
  }
  lua_pushnumber(L, engine::trigger_time(values[0], values[1], values[2], values[3], values[4],
                                         values[5], values[6]));
  return 1;
}

// The keys of an analytic.*{} table: parameters by name, over a copy of the current ones (then
// validated), and the function's own keys (numbers). Runs inside guarded(): non-raising reads.
struct AnalyticArgs {
  engine::Params params;
  std::vector<std::pair<std::string, double>> own;
  [[nodiscard]] double get(std::string_view key, double fallback) const {
    for (const auto& [k, v] : own)
      if (k == key) return v;
    return fallback;
  }
  [[nodiscard]] bool has(std::string_view key) const {
    for (const auto& kv : own)
      if (kv.first == key) return true;
    return false;
  }
};

void read_analytic_args(lua_State* L, const Context& c, const std::string& function,
                        std::span<const std::string_view> own_keys, AnalyticArgs& out) {
  out.params = c.sim ? c.sim->params() : c.params;
  if (!lua_istable(L, 1)) return;
  lua_pushnil(L);
  while (lua_next(L, 1)) {
    if (lua_type(L, -2) != LUA_TSTRING)
      throw std::invalid_argument(function + ": keys must be names");
    const std::string key = lua_tostring(L, -2);
    const int type = lua_type(L, -1);
    if (std::find(own_keys.begin(), own_keys.end(), key) != own_keys.end()) {
      if (type != LUA_TNUMBER) throw std::invalid_argument(function + ": " + key + " must be a number");
      out.own.emplace_back(key, lua_tonumber(L, -1));
    } else if (engine::find_param(key)) {
      engine::ParamValue value;
      if (type == LUA_TNUMBER) value = lua_tonumber(L, -1);
      else if (type == LUA_TBOOLEAN) value = lua_toboolean(L, -1) != 0;
      else if (type == LUA_TSTRING) value = std::string(lua_tostring(L, -1));
      else throw std::invalid_argument(function + ": " + key + " must be a number, boolean or name");
      engine::set_param(out.params, key, value);
    } else {
      std::vector<std::string_view> names(own_keys.begin(), own_keys.end());
      for (const auto& info : engine::param_table()) names.push_back(info.name);
      throw std::invalid_argument(function + ": unknown key '" + key + "' (did you mean '" +
                                  nearest(key, names) + "'?)");
    }
    lua_pop(L, 1);
  }
  engine::validate(out.params);
}

// Reads the arguments and computes the results inside guarded(), then pushes them. Nothing with
// a destructor outlives guarded(): raise() does not return. own_keys is a static array.
template <class Compute>
int analytic_call(lua_State* L, const char* function, std::span<const std::string_view> own_keys,
                  Compute&& compute) {
  if (lua_type(L, 1) == LUA_TUSERDATA) lua_remove(L, 1);  // analytic:f{...}
  if (!lua_isnoneornil(L, 1)) luaL_checktype(L, 1, LUA_TTABLE);
  Context& c = context(L);
  double results[2] = {0, 0};
  int count = 0;
  const bool ok = guarded(c, [&] {
    AnalyticArgs args;
    read_analytic_args(L, c, std::string("analytic.") + function, own_keys, args);
    count = compute(args, results);
  });
  if (!ok) return raise(L, c);
  for (int k = 0; k < count; ++k) lua_pushnumber(L, results[k]);
  return count;
}

double required(const AnalyticArgs& args, const char* function, const char* key) {
  if (!args.has(key))
    throw std::invalid_argument(std::string("analytic.") + function + ": give " + key);
  return args.get(key, 0);
}

// Times and intensities are finite and >= 0.
double non_negative(double value, const char* function, const char* key) {
  if (!(value >= 0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("analytic.") + function + ": " + key +
                                " must be a finite number >= 0");
  return value;
}

// analytic.trigger_time_saturated{ ... }: Eq. 18 under effective stress for a saturated block
// whose pore pressure rises from pore_pressure_ratio (default 0) with the infiltration lag.
int l_trigger_time_saturated(lua_State* L) {
  static constexpr std::string_view kOwn[] = {"pore_pressure_ratio"};
  return analytic_call(L, "trigger_time_saturated", kOwn,
                       [](const AnalyticArgs& a, double* out) {
                         const engine::Params& p = a.params;
                         const double weight = p.mass * (1 + p.water_capacity) * p.gravity;
                         out[0] = engine::trigger_time_effective_stress(
                             p.slope_angle, weight, p.cohesion, p.static_friction_dry,
                             p.saturated_pore_pressure_ratio, p.infiltration_lag,
                             a.get("pore_pressure_ratio", 0));
                         return 1;
                       });
}

// analytic.factor_of_safety{ t = ..., intensity = ..., friction_factor = ... }: the
// infinite-slope FS at t of a block dry at t = 0 under constant rain (default: rain_intensity).
int l_factor_of_safety(lua_State* L) {
  static constexpr std::string_view kOwn[] = {"t", "intensity", "friction_factor"};
  return analytic_call(L, "factor_of_safety", kOwn,
                       [](const AnalyticArgs& a, double* out) {
                         const engine::Params& p = a.params;
                         const char* f = "factor_of_safety";
                         out[0] = engine::factor_of_safety_under_rain(
                             p, non_negative(a.get("friction_factor", 1), f, "friction_factor"),
                             p.cohesion,
                             non_negative(a.get("intensity", p.rain_intensity), f, "intensity"),
                             non_negative(required(a, f, "t"), f, "t"));
                         return 1;
                       });
}

// analytic.critical_rain_intensity{ horizon = ..., friction_factor = ... }.
int l_critical_rain_intensity(lua_State* L) {
  static constexpr std::string_view kOwn[] = {"horizon", "friction_factor"};
  return analytic_call(L, "critical_rain_intensity", kOwn,
                       [](const AnalyticArgs& a, double* out) {
                         const engine::Params& p = a.params;
                         const char* f = "critical_rain_intensity";
                         out[0] = engine::critical_rain_intensity(
                             p, non_negative(a.get("friction_factor", 1), f, "friction_factor"),
                             p.cohesion, non_negative(required(a, f, "horizon"), f, "horizon"));
                         return 1;
                       });
}

// analytic.water{ t = ..., intensity = ... }: saturation and pore pressure ratio at t under
// constant rain from a dry soil (reservoir hydrology, mean intake).
int l_water(lua_State* L) {
  static constexpr std::string_view kOwn[] = {"t", "intensity"};
  return analytic_call(L, "water", kOwn, [](const AnalyticArgs& a, double* out) {
    const engine::Params& p = a.params;
    const engine::WaterState w = engine::constant_rain_response(
        p, non_negative(a.get("intensity", p.rain_intensity), "water", "intensity"),
        non_negative(required(a, "water", "t"), "water", "t"));
    out[0] = w.saturation;
    out[1] = w.pore_pressure_ratio;
    return 2;
  });
}

}  // namespace

int l_fields(lua_State* L) {
  static const char* const kObjects[] = {"state", "clock", nullptr};
  return luaL_checkoption(L, 1, nullptr, kObjects) == 0 ? push_fields(L, kStateFields, "state")
                                                         : push_fields(L, kClockFields, "clock");
}

void push_api_object(lua_State* L, const char* name, const luaL_Reg* methods,
                     lua_CFunction index) {
  lua_newuserdatauv(L, 0, 0);
  lua_createtable(L, 0, 5);
  if (methods) {
    lua_newtable(L);
    luaL_setfuncs(L, methods, 0);
  } else {
    lua_pushcfunction(L, index);
  }
  lua_setfield(L, -2, "__index");
  lua_pushstring(L, name);
  lua_pushcclosure(L, l_readonly, 1);
  lua_setfield(L, -2, "__newindex");
  lua_pushliteral(L, "locked");
  lua_setfield(L, -2, "__metatable");
  lua_pushfstring(L, "<rainslide %s>", name);
  lua_pushcclosure(L, l_object_name, 1);
  lua_setfield(L, -2, "__tostring");
  lua_setmetatable(L, -2);
}

void push_event(lua_State* L, const engine::EventRecord& e) {
  lua_createtable(L, 0, 14);
  set_integer(L, "id", e.id);
  set_number(L, "trigger_time", e.trigger_time);
  set_number(L, "start_time", e.start_dynamics_time);
  if (!e.ongoing()) set_number(L, "end_time", e.end_dynamics_time);
  set_number(L, "duration", e.duration);
  set_boolean(L, "ongoing", e.ongoing());
  set_integer(L, "particles", e.particles);
  set_integer(L, "left", e.left);
  set_number(L, "peak_kinetic_energy", e.peak_kinetic_energy);
  set_number(L, "kinetic_energy_integral", e.kinetic_energy_integral);
  set_integer(L, "first_particle", e.first_particle);
  set_number(L, "x", e.first_x);
  set_number(L, "y", e.first_y);
}

void open_state_api(lua_State* L, int base) {
  static const luaL_Reg functions[] = {{"particle", l_particle},
                                       {"events", l_events},
                                       {"last_event", l_last_event},
                                       {"triggers", l_triggers},
                                       {nullptr, nullptr}};
  lua_pushvalue(L, base);
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
  push_api_object(L, "clock", nullptr, l_clock_index);
  lua_setfield(L, base, "clock");
  push_api_object(L, "state", nullptr, l_state_index);
  lua_setfield(L, base, "state");
  static const luaL_Reg analytic[] = {{"trigger_time", l_trigger_time},
                                      {"trigger_time_saturated", l_trigger_time_saturated},
                                      {"factor_of_safety", l_factor_of_safety},
                                      {"critical_rain_intensity", l_critical_rain_intensity},
                                      {"water", l_water},
                                      {nullptr, nullptr}};
  push_api_object(L, "analytic", analytic, nullptr);
  lua_setfield(L, base, "analytic");
}

}  // namespace rainslide::script
