// The interpreter of one scenario: limited allocator, instruction budget, safe libraries, require.
#pragma once

#include "script/context.hpp"

namespace rainslide::script {

// Creates c.L with the memory cap, the safe standard libraries, the scenario API, the prelude
// and the scenario's fresh _ENV. Throws ScriptError.
void open_sandbox(Context& c);

// Resets the instruction budget and installs the count hook on thread.
void arm_budget(Context& c, lua_State* thread);

// Pushes a fresh environment table whose missing globals come from the (read-only) API.
void push_new_env(lua_State* L, Context& c);

}  // namespace rainslide::script
