// Run snapshots: an exact engine copy plus the journal of what was applied from outside, so a
// fresh run that replays the journal reaches the same state (Lua cannot be copied; see
// docs/architecture.md, "Snapshots and rewind").
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "engine/simulation.hpp"

namespace rainslide::app {

// Something applied to a run from outside its scenario: a UI command (Runner::apply) or a ':'
// line (Runner::run_lua), with the step it took effect before (observables().step then).
struct LuaLine {
  std::string code;
};
// From here on the run is the branch side of the scenario's ordinal-th branch(fn) call (1, 2,
// ...): that call runs fn instead of asking for a fork. A fork's new lane starts with it.
struct BranchSide {
  int ordinal = 0;
};
struct JournalEntry {
  std::int64_t step = 0;
  std::variant<engine::Command, LuaLine, BranchSide> what;
};
using Journal = std::vector<JournalEntry>;

struct RunSnapshot {
  std::string name;          // a bookmark's name, or "" for the view's automatic ring
  std::int64_t step = 0;     // steps taken when it was taken
  double rain_time = 0;      // [time] both clocks then
  double dynamics_time = 0;
  Journal journal;           // everything applied from outside up to then, in order
  std::shared_ptr<const engine::Simulation> simulation;  // the engine then, bit for bit
  [[nodiscard]] std::size_t bytes() const;  // what the snapshot holds (engine copy + journal)
};

// "" when a and b hold the same state bit for bit (particle arrays, surface fields, observables,
// events, triggers, parameters); else what differs first, e.g. "particle x[17]".
std::string first_difference(const engine::Simulation& a, const engine::Simulation& b);
// A 64-bit FNV-1a hash over the bytes of everything first_difference() compares (the same list,
// in one place): equal states have equal digests; a snapshot file keeps it to check a resume.
// Native byte order and type sizes: a file resumed on another kind of machine fails the check.
std::uint64_t state_digest(const engine::Simulation& sim);

// The folder a restored run writes to: DIR.N with the first N >= 2 that does not exist (a
// DIR that already ends in ".N" counts from its stem), so no run overwrites another.
std::filesystem::path next_free_folder(const std::filesystem::path& dir);

}  // namespace rainslide::app
