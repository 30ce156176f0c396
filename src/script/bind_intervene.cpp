// Lua bindings for hands on the hillside: cut, add_load (Lua has its own load), drain, roots, wall, undo, asset, and cell(x, y)
// and hits() to look at the result (docs/lua-api.md "Interventions and assets").
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "script/bindings.hpp"

namespace rainslide::script {
namespace {

// t[key] as a number; `fallback` when absent (NaN: required).
double field_number(lua_State* L, const char* fn, const char* key, double fallback) {
  lua_getfield(L, 1, key);
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    if (std::isnan(fallback)) luaL_error(L, "%s{}: %s is missing", fn, key);
    return fallback;
  }
  if (!lua_isnumber(L, -1))
    luaL_error(L, "%s{}: %s must be a number, got a %s", fn, key, luaL_typename(L, -1));
  const double v = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return v;
}

const engine::Params& params_now(const Context& c) { return c.sim ? c.sim->params() : c.params; }

// At the top of the file the command waits for the run's start; during the run it acts now.
int send(lua_State* L, Context& c, const engine::Command& command) {
  if (c.phase == Phase::kSetup) {
    if (!guarded(c, [&] {
          if (const auto* iv = std::get_if<engine::Intervene>(&command))
            engine::check_intervention(*iv, c.params);
          c.setup_commands.push_back(command);
        }))
      return raise(L, c);
    return 0;
  }
  require_simulation(L, c, "an intervention");
  if (!guarded(c, [&] { c.sim->apply(command); })) return raise(L, c);
  return 0;
}

constexpr double kRequired = std::numeric_limits<double>::quiet_NaN();

int intervene(lua_State* L, engine::InterventionKind kind, const char* amount_key,
              double amount_fallback) {
  const char* fn = kind == engine::InterventionKind::kLoad ? "add_load" : engine::intervention_name(kind);
  luaL_checktype(L, 1, LUA_TTABLE);
  Context& c = context(L);
  engine::Intervene iv;
  iv.kind = kind;
  iv.region.x = field_number(L, fn, "x", kRequired);
  if (kind == engine::InterventionKind::kWall) {
    iv.region.y = field_number(L, fn, "y", 0);
    iv.region.h = field_number(L, fn, "h", params_now(c).slope_width - iv.region.y);
  } else {
    iv.region.y = field_number(L, fn, "y", kRequired);
    iv.region.w = field_number(L, fn, "w", kRequired);
    iv.region.h = field_number(L, fn, "h", kRequired);
  }
  if (amount_key) iv.amount = field_number(L, fn, amount_key, amount_fallback);
  return send(L, c, iv);
}

int l_cut(lua_State* L) { return intervene(L, engine::InterventionKind::kCut, nullptr, 0); }
int l_load(lua_State* L) { return intervene(L, engine::InterventionKind::kLoad, "mass", kRequired); }
int l_drain(lua_State* L) { return intervene(L, engine::InterventionKind::kDrain, "level", 0.2); }
int l_roots(lua_State* L) {
  return intervene(L, engine::InterventionKind::kRoots, "cohesion", kRequired);
}
int l_wall(lua_State* L) { return intervene(L, engine::InterventionKind::kWall, nullptr, 0); }

int l_undo(lua_State* L) {
  Context& c = context(L);
  if (c.phase == Phase::kSetup) {
    if (c.setup_commands.empty()) return luaL_error(L, "undo(): no intervention is in force");
    c.setup_commands.pop_back();
    return 0;
  }
  return send(L, c, engine::UndoIntervention{});
}

int l_asset(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  Context& c = context(L);
  lua_getfield(L, 1, "name");
  if (lua_type(L, -1) != LUA_TSTRING) return luaL_error(L, "asset{}: name must be a string");
  engine::PlaceAsset a;
  a.name = lua_tostring(L, -1);
  lua_pop(L, 1);
  a.region = {field_number(L, "asset", "x", kRequired), field_number(L, "asset", "y", kRequired),
              field_number(L, "asset", "w", kRequired), field_number(L, "asset", "h", kRequired)};
  if (a.name.empty() || !(a.region.w > 0) || !(a.region.h > 0) || !std::isfinite(a.region.x) ||
      !std::isfinite(a.region.y) || !std::isfinite(a.region.w) || !std::isfinite(a.region.h))
    return luaL_error(L, "asset{}: give a name and finite x, y and w > 0, h > 0");
  return send(L, c, a);
}

void set_number(lua_State* L, const char* key, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, key);
}

// The particle on the slope nearest to (x, y), within one grid spacing; -1 when none.
int particle_near(const engine::Simulation& sim, double x, double y) {
  const engine::Particles& p = sim.particles();
  const double reach = sim.params().grid_spacing;
  int best = -1;
  double best2 = reach * reach;
  for (int i = 0; i < p.size(); ++i) {
    if (p.status[i] == engine::ParticleStatus::kLeft) continue;
    const double d2 = (p.x[i] - x) * (p.x[i] - x) + (p.y[i] - y) * (p.y[i] - y);
    if (d2 < best2) {
      best2 = d2;
      best = i;
    }
  }
  return best;
}

int l_cell(lua_State* L) {
  const double x = luaL_checknumber(L, 1), y = luaL_checknumber(L, 2);
  Context& c = context(L);
  require_simulation(L, c, "cell()");
  const engine::Simulation& sim = *c.sim;
  const engine::Params& p = sim.params();
  if (!(x >= 0 && x < p.slope_length && y >= 0 && y < p.slope_width))
    return luaL_error(L, "cell(%f, %f): outside the slope [0, %f) x [0, %f)", x, y,
                      p.slope_length, p.slope_width);
  const engine::Surface& s = sim.surface();
  const int cx = s.cell_x(x), cy = s.cell_y(y);
  lua_createtable(L, 0, 16);
  set_number(L, "x", x);
  set_number(L, "y", y);
  set_number(L, "friction_factor", s.friction_factor(cx, cy));
  set_number(L, "static_friction", sim.static_friction() * s.friction_factor(cx, cy));
  set_number(L, "cohesion", s.cohesion(cx, cy));
  const bool flat = p.toe >= 0 && x > p.toe;
  set_number(L, "slope", flat ? 0 : p.slope_angle);
  std::string asset;
  for (const engine::Asset& a : sim.interventions().assets)
    if (asset.empty() && a.region.contains(x, y)) asset = a.name;
  if (!asset.empty()) {
    lua_pushstring(L, asset.c_str());
    lua_setfield(L, -2, "asset");
  }
  const int i = particle_near(sim, x, y);
  if (i < 0) return 1;  // bare ground (cut, or slid away)
  lua_pushinteger(L, i);
  lua_setfield(L, -2, "particle");
  set_number(L, "water", sim.particles().water[i]);
  set_number(L, "saturation", sim.saturation_at(i));
  set_number(L, "pore_pressure_ratio", sim.particles().pore_pressure_ratio[i]);
  const engine::Simulation::ForceBalance b = sim.force_balance(i);
  set_number(L, "driving", b.driving);
  set_number(L, "resisting", b.resisting);
  set_number(L, "factor_of_safety", b.factor_of_safety);
  set_number(L, "infinite_slope_factor_of_safety", sim.infinite_slope_factor_of_safety(i));
  lua_pushboolean(L, sim.particles().status[i] == engine::ParticleStatus::kMoving);
  lua_setfield(L, -2, "moving");
  lua_pushboolean(L, sim.held_by_wall(i));
  lua_setfield(L, -2, "held_by_wall");
  return 1;
}

int l_hits(lua_State* L) {
  Context& c = context(L);
  require_simulation(L, c, "hits()");
  const auto& hits = c.sim->hits();
  lua_createtable(L, static_cast<int>(hits.size()), 0);
  for (std::size_t k = 0; k < hits.size(); ++k) {
    push_hit(L, *c.sim, hits[k]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  return 1;
}

int l_wall_force(lua_State* L) {
  Context& c = context(L);
  require_simulation(L, c, "wall_force()");
  lua_pushnumber(L, c.sim->wall_force());
  return 1;
}

}  // namespace

void push_hit(lua_State* L, const engine::Simulation& sim, const engine::HitRecord& hit) {
  lua_createtable(L, 0, 8);
  lua_pushstring(L, sim.interventions().assets[static_cast<std::size_t>(hit.asset)].name.c_str());
  lua_setfield(L, -2, "asset");
  lua_pushinteger(L, static_cast<lua_Integer>(hit.event));
  lua_setfield(L, -2, "event");
  set_number(L, "rain_time", hit.rain_time);
  set_number(L, "dynamics_time", hit.dynamics_time);
  lua_pushinteger(L, hit.particles);
  lua_setfield(L, -2, "particles");
  set_number(L, "kinetic_energy", hit.kinetic_energy);
}

void open_intervene_api(lua_State* L, int base) {
  static const luaL_Reg functions[] = {
      {"cut", l_cut},     {"add_load", l_load},   {"drain", l_drain}, {"roots", l_roots},
      {"wall", l_wall},   {"undo", l_undo},   {"asset", l_asset}, {"cell", l_cell},
      {"hits", l_hits},   {"wall_force", l_wall_force}, {nullptr, nullptr}};
  lua_pushvalue(L, base);
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
}

}  // namespace rainslide::script
