// The interpreter of one scenario: limited allocator, instruction budget, safe libraries, require.
#pragma once

#include "script/context.hpp"

namespace rainslide::script {

// Creates c.L with the memory cap, the safe standard libraries, the scenario API, the prelude
// and the scenario's fresh _ENV. Throws ScriptError.
void open_sandbox(Context& c);

// Resets the instruction budget and installs the count hook on thread.
void arm_budget(Context& c, lua_State* thread);

// Charges instructions (work done in C on the script's behalf, e.g. pattern matching) to the
// running callback's budget and polls the interruption; raises the budget's or the
// interruption's error, which no pcall keeps, once the callback must end.
void charge_budget(lua_State* L, std::uint64_t instructions);

// Pushes a fresh environment table whose missing globals come from the (read-only) API.
void push_new_env(lua_State* L, Context& c);

}  // namespace rainslide::script
