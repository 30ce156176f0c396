// Fuzz target: a scenario text loaded in the sandbox and run for a few steps on a 4 x 4 grid,
// under a small instruction budget and memory cap.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "script/scenario.hpp"

using namespace rainslide;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string code(reinterpret_cast<const char*>(data), size);
  script::ScenarioOptions options;
  options.lua_dir = RAINSLIDE_LUA_DIR;
  options.instruction_budget = 200'000;
  options.memory_limit = 16u << 20;
  // What a run may answer: the script's error (exit 3), a parameter refused (exit 2), a
  // numerical failure (exit 4). Anything else escaping, a crash or a hang is a finding.
  try {
    auto scenario = script::Scenario::load_string(code, "fuzz.lua", options);
    engine::Params params = scenario->params();
    // The loader is the target: whatever slope the script asked for, a tiny one.
    params.grid_nx = 4;
    params.grid_ny = 4;
    params.grid_spacing = 1;
    params.slope_length = 8;
    params.slope_width = 8;
    params.cutoff = 1;
    params.surface_cell = 1;
    params.toe = -1;
    // A step that cannot be integrated fails after this many sub-steps, not 100 000: the
    // failure is what is fuzzed, its slowness would read as a hang.
    params.max_substeps = 1000;
    engine::Simulation sim(params);
    scenario->attach(sim);
    for (int k = 0; k < 20; ++k) {
      sim.step();
      if (scenario->after_step(sim).stop) break;
    }
  } catch (const script::ScriptError&) {
  } catch (const std::invalid_argument&) {
  } catch (const engine::NumericalError&) {
  }
  return 0;
}
