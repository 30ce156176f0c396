// The part of the scenario API written in Lua (trusted; runs once per interpreter).
#pragma once

namespace rainslide::script {

// Called with (api, raw): completes `api` (say, print, pairs, pcall, xpcall, coroutine.resume,
// hyetograph) and returns the formatter of ':' line results.
extern const char* const kPrelude;

}  // namespace rainslide::script
