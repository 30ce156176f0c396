// A recorded session as session{} describes it: the recipe of a run (the options it was started
// with and its scenario's text) and what was applied to it from outside, at the steps it took
// effect. The app replays it (app/session.hpp); this layer only reads it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/simulation.hpp"

namespace rainslide::script {

inline constexpr int kSessionFormat = 1;  // session{ format = ... } this build reads and writes

struct SessionEntry {
  enum class Kind { kCommand, kLua, kBranchSide };
  std::int64_t step = 0;      // applied before the step after this one (observables().step then)
  Kind kind = Kind::kLua;
  engine::Command command;    // kCommand: a UI command (rain, a parameter, a painted field)
  std::string lua;            // kLua: a ':' line
  int branch_side = 0;        // kBranchSide: the ordinal of the branch(fn) call this run takes
};

struct Session {
  std::string scenario;                 // a preset name, or the scenario file's path as first run
  std::optional<std::string> source;    // that file's text; absent for a preset
  std::optional<std::uint64_t> seed;    // --seed, when it was given
  std::string reading;                  // --reading, or "" for the scenario's own
  std::vector<std::pair<std::string, std::string>> overrides;  // --set key=value, in order
  double horizon = -1;                  // [time] --until; < 0: the scenario's own
  double dynamics_limit = -1;           // [time] < 0: automatic
  double frame_interval = -1;           // [time] --frames; < 0: none
  double event_frame_interval = -1;     // [time] --frames-during-events; < 0: none
  int quiet_stride = 10;                // --quiet-stride
  std::string initial_frames;           // --from, or ""
  bool script_errors_pause = false;     // a failing callback was disabled and the run went on
                                        // (the live view's policy), rather than ending it
  std::vector<SessionEntry> journal;    // in the order they were applied
};

}  // namespace rainslide::script
