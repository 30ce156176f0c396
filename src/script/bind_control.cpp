// Lua bindings that act on the run or the app: pause, stop, export.csv/plots, paint.
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "script/bindings.hpp"

namespace rainslide::script {
namespace {

int l_pause(lua_State* L) {
  context(L).pending.pause = true;
  return 0;
}

// next_avalanche(): the live view runs at full speed to the next event's start, slows down to
// watch it and pauses at its end; a headless run (already at full speed) goes on.
int l_next_avalanche(lua_State* L) {
  context(L).pending.next_avalanche = true;
  return 0;
}

// branch(fn [, label]): forks the run into two lanes that differ by fn. This run goes on as it
// is and asks the app for a new lane; that lane replays the run to here and, being the branch
// side of this call (the calls are numbered in order, so both lanes count alike), runs fn.
// Returns true where fn ran, false where the fork was asked for.
int l_branch(lua_State* L) {
  luaL_checktype(L, 1, LUA_TFUNCTION);
  const char* label = luaL_optstring(L, 2, "");
  Context& c = context(L);
  require_simulation(L, c, "branch()");
  const int ordinal = ++c.branch_calls;
  if (std::find(c.branch_sides.begin(), c.branch_sides.end(), ordinal) != c.branch_sides.end()) {
    lua_pushvalue(L, 1);
    lua_call(L, 0, 0);
    lua_pushboolean(L, 1);
    return 1;
  }
  if (c.pending.fork == 0) {
    if (!guarded(c, [&] {
          c.pending.fork = ordinal;
          c.pending.fork_label = label;
        }))
      return raise(L, c);
  }
  lua_pushboolean(L, 0);
  return 1;
}

int l_stop(lua_State* L) {
  context(L).pending.stop = true;
  return 0;
}

// File names come from untrusted scripts: a plain name, no folders, no leading dot.
bool valid_export_name(const char* name) {
  const std::size_t n = std::strlen(name);
  if (n > 64 || (n > 0 && name[0] == '.')) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const char ch = name[i];
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '_' || ch == '-' || ch == '.';
    if (!ok) return false;
  }
  return true;
}

int request_export(lua_State* L, const char* kind) {
  const int arg = lua_type(L, 1) == LUA_TUSERDATA ? 2 : 1;  // export:csv() works too
  const char* name = luaL_optstring(L, arg, "");
  if (!valid_export_name(name))
    return luaL_error(L,
                      "export.%s: name '%s' may only use letters, digits, '_', '-' and '.' "
                      "(at most 64, not starting with '.'); files go to the run's folder",
                      kind, name);
  Context& c = context(L);
  if (!guarded(c, [&] { c.pending.exports.push_back({kind, name}); })) return raise(L, c);
  return 0;
}

int l_export_csv(lua_State* L) { return request_export(L, "csv"); }
int l_export_plots(lua_State* L) { return request_export(L, "plots"); }

// Bookmark names: as export names, so they can name files later (save/resume).
int l_snapshot(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  if (name[0] == '\0' || !valid_export_name(name))
    return luaL_error(L, "snapshot: name '%s' may only use letters, digits, '_', '-' and '.' "
                         "(1 to 64, not starting with '.')", name);
  Context& c = context(L);
  require_simulation(L, c, "snapshot()");
  if (!guarded(c, [&] {
        c.pending.snapshots.emplace_back(name);
        const auto& o = c.sim->observables();
        std::erase_if(c.bookmarks, [&](const BookmarkInfo& b) { return b.name == name; });
        c.bookmarks.push_back({name, o.step, o.rain_time, o.dynamics_time});
      }))
    return raise(L, c);
  return 0;
}

int l_restore(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  Context& c = context(L);
  require_simulation(L, c, "restore()");
  if (!guarded(c, [&] {
        std::string known;
        for (const BookmarkInfo& b : c.bookmarks) {
          if (b.name == name) {
            c.pending.restore = name;
            return;
          }
          known += (known.empty() ? "" : ", ") + b.name;
        }
        throw std::invalid_argument("restore: no bookmark '" + std::string(name) + "' (" +
                                    (known.empty() ? "none yet: snapshot(name) or 'b' sets one"
                                                   : "bookmarks: " + known) +
                                    ")");
      }))
    return raise(L, c);
  return 0;
}

int l_bookmarks(lua_State* L) {
  Context& c = context(L);
  lua_createtable(L, static_cast<int>(std::min<std::size_t>(c.bookmarks.size(), 1u << 20)), 0);
  for (std::size_t k = 0; k < c.bookmarks.size(); ++k) {
    const BookmarkInfo& b = c.bookmarks[k];
    lua_createtable(L, 0, 4);
    lua_pushstring(L, b.name.c_str());
    lua_setfield(L, -2, "name");
    lua_pushinteger(L, static_cast<lua_Integer>(b.step));
    lua_setfield(L, -2, "step");
    lua_pushnumber(L, b.rain_time);
    lua_setfield(L, -2, "t");
    lua_pushnumber(L, b.dynamics_time);
    lua_setfield(L, -2, "dynamics_time");
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  return 1;
}

engine::SurfaceField check_field(lua_State* L, int idx) {
  static const char* const kFields[] = {"cohesion", "friction_factor", nullptr};
  return luaL_checkoption(L, idx, nullptr, kFields) == 0 ? engine::SurfaceField::kCohesion
                                                         : engine::SurfaceField::kFrictionFactor;
}

int l_paint(lua_State* L) {
  const engine::SurfaceField field = check_field(L, 1);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  Context& c = context(L);
  if (c.painting) return luaL_error(L, "paint() cannot be called from inside a paint function");
  if (c.phase == Phase::kSetup) {  // the surface exists once the run starts
    lua_pushvalue(L, 2);
    const int ref = luaL_ref(L, LUA_REGISTRYINDEX);
    if (!guarded(c, [&] { c.paints.push_back({field, ref, site_of(L, 2)}); })) {
      luaL_unref(L, LUA_REGISTRYINDEX, ref);
      return raise(L, c);
    }
    return 0;
  }
  require_simulation(L, c, "paint()");
  return paint_now(L, c, field, 2);
}

}  // namespace

int paint_now(lua_State* L, Context& c, engine::SurfaceField field, int fn) {
  const bool cohesion = field == engine::SurfaceField::kCohesion;
  if (!guarded(c, [&] {
        const engine::Surface& s = c.sim->surface();
        c.paint_buffer = cohesion ? s.cohesion : s.friction_factor;
      }))
    return raise(L, c);
  const double cell = c.sim->surface().cell;
  const auto rows = c.paint_buffer.rows(), cols = c.paint_buffer.cols();
  c.painting = true;
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      const double x = (static_cast<double>(i) + 0.5) * cell;
      const double y = (static_cast<double>(j) + 0.5) * cell;
      lua_pushvalue(L, fn);
      lua_pushnumber(L, x);
      lua_pushnumber(L, y);
      lua_pushnumber(L, c.paint_buffer(i, j));
      lua_call(L, 3, 1);
      const int type = lua_type(L, -1);
      if (type == LUA_TNUMBER) {
        c.paint_buffer(i, j) = lua_tonumber(L, -1);
      } else if (type != LUA_TNIL) {
        c.painting = false;
        return luaL_error(L,
                          "paint(\"%s\"): the function returned a %s at x = %f, y = %f "
                          "(return a number, or nil to keep the value)",
                          cohesion ? "cohesion" : "friction_factor", lua_typename(L, type), x, y);
      }
      lua_pop(L, 1);
    }
  }
  c.painting = false;
  if (!guarded(c, [&] {
        try {
          c.sim->apply(engine::PaintSurface{field, c.paint_buffer});
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(std::string("paint(): ") + e.what());
        }
      }))
    return raise(L, c);
  return 0;
}

void open_control_api(lua_State* L, int base) {
  static const luaL_Reg functions[] = {
      {"pause", l_pause},       {"stop", l_stop},       {"paint", l_paint},
      {"snapshot", l_snapshot}, {"restore", l_restore}, {"bookmarks", l_bookmarks},
      {"next_avalanche", l_next_avalanche}, {"branch", l_branch}, {nullptr, nullptr}};
  lua_pushvalue(L, base);
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
  static const luaL_Reg exports[] = {
      {"csv", l_export_csv}, {"plots", l_export_plots}, {nullptr, nullptr}};
  push_api_object(L, "export", exports, nullptr);
  lua_setfield(L, base, "export");
}

}  // namespace rainslide::script
