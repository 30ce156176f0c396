// The scenario API's C functions, grouped by area (bind_*.cpp), and helpers they share.
#pragma once

#include "script/context.hpp"

namespace rainslide::script {

// Each adds its functions to the API table at absolute stack index `base`.
void open_setup_api(lua_State* L, int base);     // scenario, set, param, rain
void open_schedule_api(lua_State* L, int base);  // at, every, when, on_*, lesson, wait*
void open_state_api(lua_State* L, int base);     // clock, state, particle, events, analytic
void open_control_api(lua_State* L, int base);   // pause, stop, export, paint
void open_session_api(lua_State* L, int base);   // session
void open_intervene_api(lua_State* L, int base); // cut, load, drain, roots, wall, undo, asset, cell
// Pushes one hit as a table (see docs/lua-api.md "asset{}").
void push_hit(lua_State* L, const engine::Simulation& sim, const engine::HitRecord& hit);

// Pushes one event as a table (see docs/lua-api.md "events()").
void push_event(lua_State* L, const engine::EventRecord& event);
// Paints field with the function at stack index fn, called per surface cell as fn(x, y, old).
int paint_now(lua_State* L, Context& c, engine::SurfaceField field, int fn);
// Errors unless a simulation is attached; `what` names the caller in the message.
void require_simulation(lua_State* L, Context& c, const char* what);
// A read-only API object: a userdata whose metatable has __index (the function on the stack
// top, or the methods), __newindex raising, __metatable "locked". Leaves it on the stack.
void push_api_object(lua_State* L, const char* name, const luaL_Reg* methods,
                     lua_CFunction index);
// raw.fields("state" | "clock"): every field of that object as {name, value} pairs, for the
// prelude's formatter of ':' line results.
int l_fields(lua_State* L);
// A sweep file's summary(run): pushes `run` as a table; reads the returned table at the top
// into figures (string keys, finite numbers; anything else raises naming the key).
void push_run_digest(lua_State* L, Context& c, const RunDigest& run);
int read_summary(lua_State* L, Context& c, std::vector<std::pair<std::string, double>>& figures);
void open_sweep_api(lua_State* L, int base);  // sweep
// The number of events that have ended (all but an ongoing last one).
std::size_t ended_events(const std::vector<engine::EventRecord>& events);

}  // namespace rainslide::script
