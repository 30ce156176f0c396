// session.lua: a run written as a Lua scenario (session{}) that `rainslide run` replays to the
// same outputs byte for byte: the run's options, its scenario's text and its journal.
#pragma once

#include <filesystem>
#include <string>

#include "app/runner.hpp"
#include "script/session.hpp"

namespace rainslide::app {

// The text of DIR/session.lua for this run now: its recipe and everything in its journal.
// Numbers are written so that they read back bit for bit (shortest round trip), strings so that
// they read back byte for byte.
std::string session_lua(const Runner& runner);

// A run of a session: when options.scenario names a .lua file whose top level calls session{},
// the options of the run it recorded, with its journal to replay (options.journal) and its
// scenario's text (options.scenario_source); the command line's --seed, --reading, --until,
// --frames and --from win over the recorded ones and its --set come after them. Any other
// file or a preset: options unchanged. Throws what loading a scenario throws.
RunOptions open_session(RunOptions options);
// The same from a session's text (a snapshot file's); chunk_name names it in messages.
RunOptions open_session_text(RunOptions options, const std::string& text,
                             const std::string& chunk_name);
// The options a recorded session stands for, on top of the command line's (as above).
RunOptions session_options(RunOptions options, const script::Session& session);

// What luaL_loadfile would run of a file's text: without a UTF-8 byte-order mark, a first line
// starting with '#' turned into a comment (so line numbers stay).
std::string as_loaded(std::string text);

// Writes text to FILE.tmp, then renames it over file, so a reader sees the old or the new
// whole. Throws std::runtime_error naming the file and the reason.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace rainslide::app
