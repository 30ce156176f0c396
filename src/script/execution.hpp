// Running script code: every callback on a worker coroutine under the instruction budget, so a
// failure keeps its stack for the traceback; lessons on their own coroutines.
#pragma once

#include "script/context.hpp"

namespace rainslide::script {

enum class TaskKind {
  kChunk,      // the scenario's top level
  kCall,       // fn()
  kCondition,  // fn() -> truthy?
  kEvent,      // fn(event)
  kHit,        // fn(hit): an avalanche reached an asset
  kLine,       // the ':' line
  kPaint,      // a paint() deferred from the top level
  kRainStop,   // built-in: rain(0) at a preset's stop time (no Lua function)
  kSummary,    // a sweep file's summary(run) -> { name = number }
};

struct Task {
  TaskKind kind = TaskKind::kCall;
  int ref = LUA_NOREF;           // the Lua function
  std::size_t event = 0;         // kEvent: index into sim->events(); kHit: into sim->hits()
  engine::SurfaceField field = engine::SurfaceField::kCohesion;  // kPaint
  const std::string* code = nullptr;  // kLine
  Site site;                     // where the function was written (fallback error location)
  // Results.
  bool truthy = false;           // kCondition
  std::string text;              // kLine: the formatted value, empty for statements
  const RunDigest* digest = nullptr;                     // kSummary: its argument
  std::vector<std::pair<std::string, double>> figures;   // kSummary: its result
};

// Runs task on the worker thread. Throws ScriptError.
void run_task(Context& c, Task& task);

// Resumes lesson k (starting it the first time). Throws ScriptError.
void resume_lesson(Context& c, std::size_t k);

}  // namespace rainslide::script
