// Shared helpers of the script tests: load a snippet, run it against a small simulation.
#pragma once

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "script/scenario.hpp"

namespace rainslide::script::testing {

inline ScenarioOptions test_options() {
  ScenarioOptions options;
  options.lua_dir = std::string(RAINSLIDE_SOURCE_DIR) + "/lua";
  options.instruction_budget = 5'000'000;
  options.memory_limit = 16u << 20;
  return options;
}

// A few particles so that steps are cheap; snippets may override with set{}.
inline const char* const kSmall = "set { grid_nx = 4, grid_ny = 4 }\n";

// A scenario attached to its own simulation, collecting everything it asks for.
struct Run {
  std::unique_ptr<Scenario> scenario;
  std::unique_ptr<engine::Simulation> sim;
  std::vector<std::string> messages;
  std::vector<ExportRequest> exports;
  int pauses = 0;
  int forks = 0;  // steps whose requests asked to fork (branch())
  bool stopped = false;

  explicit Run(const std::string& code, const std::string& chunk = "scenarios/test.lua",
               ScenarioOptions options = test_options())
      : scenario(Scenario::load_string(code, chunk, options)) {
    start();
  }
  explicit Run(std::unique_ptr<Scenario> loaded) : scenario(std::move(loaded)) { start(); }
  Run(std::unique_ptr<Scenario> loaded, const engine::Params& params)
      : scenario(std::move(loaded)) {
    start(params);
  }

  void start() { start(scenario->params()); }
  void start(const engine::Params& params) {
    sim = std::make_unique<engine::Simulation>(params);
    scenario->attach(*sim);
  }
  void collect(StepRequests r) {
    for (auto& m : r.messages) messages.push_back(m);
    for (auto& e : r.exports) exports.push_back(e);
    if (r.pause) ++pauses;
    if (r.fork > 0) ++forks;
    if (r.stop) stopped = true;
  }
  // Steps until n steps are done or the script stops the run.
  void steps(int n) {
    for (int k = 0; k < n && !stopped; ++k) {
      sim->step();
      collect(scenario->after_step(*sim));
    }
  }
  // Steps until the rain clock reaches t (or stop).
  void until(double t, int max_steps = 10'000'000) {
    for (int k = 0; k < max_steps && !stopped && sim->observables().rain_time < t; ++k) {
      sim->step();
      collect(scenario->after_step(*sim));
    }
  }
  std::string line(const std::string& code) {
    const auto before = messages.size();
    collect(scenario->run_line(*sim, code));
    return messages.size() > before ? messages.back() : std::string();
  }
};

// The ScriptError a load throws (fails the test if none).
inline ScriptError load_error(const std::string& code, const std::string& chunk = "scenarios/x.lua",
                              ScenarioOptions options = test_options()) {
  try {
    Scenario::load_string(code, chunk, options);
  } catch (const ScriptError& e) {
    return e;
  }
  FAIL("expected a ScriptError from: " << code);
  throw;  // unreachable
}

// The ScriptError running n steps throws.
inline ScriptError run_error(const std::string& code, int n = 20,
                             const std::string& chunk = "scenarios/x.lua",
                             ScenarioOptions options = test_options()) {
  try {
    Run run(code, chunk, options);
    run.steps(n);
  } catch (const ScriptError& e) {
    return e;
  }
  FAIL("expected a ScriptError while running: " << code);
  throw;  // unreachable
}

}  // namespace rainslide::script::testing
