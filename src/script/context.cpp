// Context helpers: error storage, clocks, message limits, nearest-name suggestions.
#include "script/context.hpp"

#include "engine/param_table.hpp"

#include <algorithm>
#include <cstring>

namespace rainslide::script {

Context::~Context() {
  if (L) {
    sim = nullptr;  // finalizers may run script code; they must not see a dead simulation
    budget_left = options.instruction_budget;
    budget_exhausted = false;
    lua_close(L);
  }
}

std::size_t Context::callback_count() const {
  return timers.size() + watches.size() + on_start.size() + on_step.size() +
         on_event_start.size() + on_event_end.size() + on_hit.size() + lessons.size() + paints.size();
}

double Context::now(Clock clock) const {
  if (!sim) return 0;
  const auto& o = sim->observables();
  return clock == Clock::kRain ? o.rain_time : o.dynamics_time;
}

bool Context::fail(std::string_view message) noexcept {
  const std::size_t n = std::min(message.size(), error.capacity());
  error.assign(message.data(), n);  // within the reserve: no allocation
  return false;
}

void Context::say(std::string_view message) {
  if (pending.messages.size() > kMaxMessages) return;
  if (pending.messages.size() == kMaxMessages) {
    pending.messages.emplace_back("(further messages dropped: at most 1000 per step)");
    return;
  }
  std::string text(message.substr(0, kMaxMessageLength));
  if (message.size() > kMaxMessageLength) text += "...";
  pending.messages.push_back(std::move(text));
}

Context& context(lua_State* L) { return **static_cast<Context**>(lua_getextraspace(L)); }

int raise(lua_State* L, Context& c) { return luaL_error(L, "%s", c.error.c_str()); }

std::string nearest(std::string_view name, const std::vector<std::string_view>& candidates) {
  return engine::nearest_name(name, candidates);
}

void note_finished(Context& c, CallbackInfo info) {
  if (c.finished.size() >= kFinishedKept) c.finished.pop_front();
  c.finished.push_back(std::move(info));
}

Site site_of(lua_State* L, int idx) {
  lua_Debug ar;
  lua_pushvalue(L, idx);
  lua_getinfo(L, ">Sl", &ar);
  Site site;
  site.file = ar.short_src;
  site.line = ar.linedefined > 0 ? ar.linedefined : 0;
  return site;
}

}  // namespace rainslide::script
