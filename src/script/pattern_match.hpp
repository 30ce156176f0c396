// Lua patterns under the instruction budget: string.find, match, gmatch and gsub.
//
// Lua's own matcher backtracks in C, where neither the count hook nor an interruption reaches:
// string.find(string.rep("a", 1e5), ".-.-.-.-.-.-.-b") would run for years. These replacements
// match the same patterns with the same results and errors (Lua 5.4's manual, section 6.4.1),
// and charge every step of the match (each item tried at each position, each byte compared) to
// the running callback's instruction budget, which also polls the interruption.
#pragma once

#include <lua.hpp>

namespace rainslide::script {

// Replaces find, match, gmatch and gsub in the string library table at index idx.
void replace_pattern_functions(lua_State* L, int idx);

}  // namespace rainslide::script
