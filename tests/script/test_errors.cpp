// Script errors read "file:line: message": asserted verbatim for the common mistakes.
#include "script_test_support.hpp"

using rainslide::script::ScriptError;
using namespace rainslide::script::testing;

TEST_CASE("a syntax error names file and line") {
  const ScriptError e = load_error("scenario { name = 'x' }\nset { slope_angle = 40 }\nat(10, function() rain(0) )\n");
  CHECK(std::string(e.what()) == "scenarios/x.lua:3: unexpected symbol near ')'");
  CHECK(e.file() == "scenarios/x.lua");
  CHECK(e.line() == 3);
}

TEST_CASE("an unknown parameter suggests the nearest one") {
  const ScriptError e = load_error("\nset { slope_angel = 40 }\n");
  CHECK(std::string(e.what()) ==
        "scenarios/x.lua:2: set{}: unknown parameter 'slope_angel' (did you mean 'slope_angle'?)");
  CHECK(std::string(load_error("print(param('cohesoin'))").what()) ==
        "scenarios/x.lua:1: param(): unknown parameter 'cohesoin' (did you mean 'cohesion'?)");
}

TEST_CASE("a value of the wrong type names the parameter and what it expects") {
  CHECK(std::string(load_error("set { slope_angle = '45' }").what()) ==
        "scenarios/x.lua:1: set{}: slope_angle must be a number, got the string \"45\"");
  CHECK(std::string(load_error("set { time_scale_separation = 1 }").what()) ==
        "scenarios/x.lua:1: set{}: time_scale_separation must be true or false, got the number 1");
  CHECK(std::string(load_error("set { lateral = true }").what()) ==
        "scenarios/x.lua:1: set{}: lateral must be one of \"open\", \"wall\", \"periodic\", got true");
  CHECK(std::string(load_error("set { grid_nx = 2.5 }").what()) ==
        "scenarios/x.lua:1: set{}: parameter grid_nx: expected a whole number");
  CHECK(std::string(load_error("set { 45 }").what()) ==
        "scenarios/x.lua:1: set: keys must be names (write set{ name = value }), got a number key");
}

TEST_CASE("values out of range are refused with the engine's rule") {
  CHECK(std::string(load_error("\n\nset { slope_angle = 95 }").what()) ==
        "scenarios/x.lua:3: set{}: parameter slope_angle = 95: must be in [0, 90) degrees");
  CHECK(std::string(load_error("rain(-1)").what()) ==
        "scenarios/x.lua:1: rain(): parameter rain_intensity = -1: must be a finite number >= 0");
}

TEST_CASE("scenario{} keys are checked") {
  CHECK(std::string(load_error("scenario { nmae = 'x' }").what()) ==
        "scenarios/x.lua:1: scenario{}: unknown key 'nmae' (did you mean 'name'? keys: name, "
        "preset, reading, horizon, seed)");
  CHECK(std::string(load_error("scenario { slope_angle = 3 }").what()) ==
        "scenarios/x.lua:1: scenario{}: 'slope_angle' is a parameter: set it with set{ "
        "slope_angle = ... }");
  CHECK(std::string(load_error("scenario { preset = 'sim9' }").what()) ==
        "scenarios/x.lua:1: unknown preset 'sim9' (known: default, sim1, sim1b, sim2, sim3)");
  CHECK(std::string(load_error("set { cohesion = 1 }\nscenario { preset = 'sim2' }").what()) ==
        "scenarios/x.lua:2: scenario{}: preset = \"sim2\" must come before set{} (it would undo "
        "those settings)");
}

TEST_CASE("a run-time error in a callback names its line and has a traceback") {
  const ScriptError e = run_error(std::string(kSmall) +
                                  "local function helper()\n  return nil + 1\nend\n"
                                  "at(0.02, function()\n  helper()\nend)\n");
  CHECK(std::string(e.what()) == "scenarios/x.lua:3: attempt to perform arithmetic on a nil value");
  CHECK(e.traceback().find("scenarios/x.lua:3: in upvalue 'helper'") != std::string::npos);
  CHECK(e.traceback().find("scenarios/x.lua:6:") != std::string::npos);
}

TEST_CASE("changing a parameter that is fixed during a run") {
  const ScriptError e = run_error(std::string(kSmall) + "at(0.01, function() set { grid_nx = 9 } end)");
  CHECK(std::string(e.what()) ==
        "scenarios/x.lua:2: set{}: grid_nx cannot change during a run (set it at the top of the file)");
  const ScriptError e2 = run_error(std::string(kSmall) + "on_step(function() set { slope_angle = 90 } end)");
  CHECK(std::string(e2.what()) ==
        "scenarios/x.lua:2: set{}: parameter slope_angle = 90: must be in [0, 90) degrees");
}

TEST_CASE("misused API calls explain themselves") {
  CHECK(std::string(load_error("print(state.moving)").what()) ==
        "scenarios/x.lua:1: state.moving: the run has not started yet (read it in on_start or a callback)");
  CHECK(std::string(load_error("wait(3)").what()) ==
        "scenarios/x.lua:1: wait() only works in the body of a lesson(function() ... end)");
  CHECK(std::string(load_error("at('soon', print)").what()) ==
        "scenarios/x.lua:1: bad argument #1 to 'at' (number expected, got string)");
  CHECK(std::string(load_error("on_event('begin', print)").what()) ==
        "scenarios/x.lua:1: bad argument #1 to 'on_event' (invalid option 'begin')");
  CHECK(std::string(load_error("export.csv('../x')").what()) ==
        "scenarios/x.lua:1: export.csv: name '../x' may only use letters, digits, '_', '-' and '.' "
        "(at most 64, not starting with '.'); files go to the run's folder");
  CHECK(std::string(load_error("hyetograph { {0, 1}, {5} }").what()) ==
        "scenarios/x.lua:1: hyetograph: entry 2 must be {time, intensity}, two numbers");
  CHECK(std::string(load_error("say('%d', 'x')").what()) ==
        "scenarios/x.lua:1: say: bad argument #2 to 'string.format' (number expected, got string)");
  const ScriptError e = run_error(std::string(kSmall) + "on_start(function() print(state.kinetic_enrgy) end)");
  CHECK(std::string(e.what()) ==
        "scenarios/x.lua:2: state has no field 'kinetic_enrgy' (did you mean 'kinetic_energy'?)");
  const ScriptError e3 = run_error(std::string(kSmall) + "on_start(function() particle(16) end)");
  CHECK(std::string(e3.what()) == "scenarios/x.lua:2: particle(16): ids run from 0 to 15");
  // A lesson waiting for NaN would never resume: refused at its line.
  const ScriptError e4 = run_error(std::string(kSmall) + "lesson(function()\n  wait_until(0/0)\nend)");
  CHECK(std::string(e4.what()) ==
        "scenarios/x.lua:3: bad argument #1 to 'wait_until' (time is not a number (NaN): the lesson "
        "would never resume)");
}

TEST_CASE("error() with a table or without position still gets a location") {
  const ScriptError e = load_error("\nerror({code = 1})\n");
  CHECK(std::string(e.what()) == "scenarios/x.lua:2: (error object is a table value)");
  const ScriptError e2 = load_error("\n\nerror('plain', 0)\n");
  CHECK(std::string(e2.what()) == "scenarios/x.lua:3: plain");
}

TEST_CASE("the ':' line reports its own errors") {
  Run run{std::string(kSmall)};
  try {
    run.line("nil + 1");
    FAIL("no error");
  } catch (const ScriptError& e) {
    CHECK(std::string(e.what()) == "(console):1: attempt to perform arithmetic on a nil value");
  }
  try {
    run.line("x = = 1");
    FAIL("no error");
  } catch (const ScriptError& e) {
    CHECK(std::string(e.what()) == "(console):1: unexpected symbol near '='");
  }
}

TEST_CASE("a missing scenario file") {
  try {
    rainslide::script::Scenario::load("scenarios/does_not_exist.lua", test_options());
    FAIL("no error");
  } catch (const ScriptError& e) {
    CHECK(std::string(e.what()) ==
          "scenarios/does_not_exist.lua:0: cannot open the scenario file (no such file)");
  }
}

namespace {

// A run whose failing callbacks are disabled (the live view's policy), collecting errors.
struct PausingRun {
  std::unique_ptr<rainslide::script::Scenario> scenario;
  std::unique_ptr<rainslide::engine::Simulation> sim;
  std::vector<std::string> messages, errors;

  explicit PausingRun(const std::string& code) {
    auto options = test_options();
    options.disable_failing_callbacks = true;
    scenario = rainslide::script::Scenario::load_string(code, "scenarios/x.lua", options);
    sim = std::make_unique<rainslide::engine::Simulation>(scenario->params());
    scenario->attach(*sim);
  }
  void collect(rainslide::script::StepRequests r) {
    for (auto& m : r.messages) messages.push_back(m);
    for (auto& e : r.errors) errors.emplace_back(e.error.what());
  }
  void steps(int n) {
    for (int k = 0; k < n; ++k) {
      sim->step();
      collect(scenario->after_step(*sim));
    }
  }
  // The state callbacks() gives the first entry of that kind.
  std::string state_of(const std::string& kind) const {
    for (const auto& info : scenario->callbacks())
      if (info.kind == kind) return rainslide::script::state_name(info.state);
    return "(none)";
  }
};

}  // namespace

TEST_CASE("a failing callback of each kind is disabled, listed, and the rest go on") {
  PausingRun run(std::string(kSmall) +
                 "local n = 0\n"
                 "on_step(function() error('step fails') end)\n"     // 3
                 "on_step(function() n = n + 1 end)\n"               // 4
                 "at(0.02, function() local t = nil; return t.x end)\n"  // 5
                 "every(0.05, function() error('every fails') end)\n"    // 6
                 "when(function() return state.movng > 25 end, function() end)\n"  // 7
                 "lesson(function() wait(0.03); error('lesson fails') end)\n"      // 8
                 "at(0.2, function() say('after: %d', n) end)\n");   // 9
  run.steps(30);  // to t = 0.3: every() would fail 6 times, on_step 30 times if not disabled
  // Each failing callback failed exactly once, in the documented order within a step (when()
  // before on_step) and in time order across steps.
  CHECK(run.errors == std::vector<std::string>{
                          "scenarios/x.lua:7: state has no field 'movng' (did you mean 'moving'?)",
                          "scenarios/x.lua:3: step fails",
                          "scenarios/x.lua:5: attempt to index a nil value (local 't')",
                          "scenarios/x.lua:8: lesson fails",
                          "scenarios/x.lua:6: every fails"});
  // The counter after the failing on_step ran in that same step and every step after: at
  // t = 0.2 (timers run before on_step) it has run in steps 1..19.
  CHECK(run.messages == std::vector<std::string>{"after: 19"});
  CHECK(run.state_of("at(0.02)") == "disabled");
  CHECK(run.state_of("every(0.05)") == "disabled");
  CHECK(run.state_of("when") == "disabled");
  CHECK(run.state_of("lesson") == "disabled");
  CHECK(run.state_of("at(0.2)") == "done");
  int active_steps = 0, disabled_steps = 0;
  for (const auto& info : run.scenario->callbacks()) {
    if (info.kind != "on_step") continue;
    CHECK(info.file == "scenarios/x.lua");
    if (info.state == rainslide::script::CallbackInfo::State::kActive) ++active_steps;
    if (info.state == rainslide::script::CallbackInfo::State::kDisabled) {
      ++disabled_steps;
      CHECK(info.line == 3);
      CHECK(info.error == "scenarios/x.lua:3: step fails");
    }
  }
  CHECK(active_steps == 1);
  CHECK(disabled_steps == 1);
}

TEST_CASE("callbacks() on the ':' line lists kind, place, state and error; a fix typed there works") {
  PausingRun run(std::string(kSmall) + "when(function() return state.movng > 25 end, function() end)\n");
  run.steps(1);
  REQUIRE(run.errors.size() == 1);
  auto line = [&](const std::string& code) {
    run.collect(run.scenario->run_line(*run.sim, code));
    return run.messages.back();
  };
  const std::string listing = line("callbacks()");
  CHECK_THAT(listing, Catch::Matchers::StartsWith("1 callback"));
  CHECK_THAT(listing, Catch::Matchers::Contains("when") &&
                          Catch::Matchers::Contains("scenarios/x.lua:2") &&
                          Catch::Matchers::Contains("disabled: scenarios/x.lua:2: state has no field 'movng'"));
  CHECK(line("#callbacks()") == "1");  // a plain list in scripts
  line("when(function() return state.moving >= 0 end, function() say('fixed') end)");
  run.steps(1);
  CHECK(run.messages.back() == "fixed");
  CHECK(run.errors.size() == 1);  // the disabled one did not run again
}

TEST_CASE("a lesson failing at its start is disabled; without the policy the first error throws") {
  PausingRun run(std::string(kSmall) + "lesson(function() error('at once') end)\non_step(function() say('on') end)\n");
  run.steps(1);  // attach's failure comes with the first step
  CHECK(run.errors == std::vector<std::string>{"scenarios/x.lua:2: at once"});
  CHECK(run.messages == std::vector<std::string>{"on"});
  CHECK(run.state_of("lesson") == "disabled");
  // The headless rule: the same script throws at attach.
  CHECK_THROWS_WITH(Run(std::string(kSmall) + "lesson(function() error('at once') end)\n"),
                    "scenarios/test.lua:2: at once");
}

TEST_CASE("the ':' line shows the state and a particle as short blocks of fields") {
  Run run(kSmall);
  run.steps(1);
  const std::string state = run.line("state");
  CHECK_THAT(state, Catch::Matchers::Contains("particles = 16") &&
                        Catch::Matchers::Contains("moving = 0") &&
                        Catch::Matchers::Contains("min_factor_of_safety = "));
  CHECK(state.find("<rainslide") == std::string::npos);
  for (const std::string& text : {state, run.line("particle(5)")}) {
    std::size_t longest = 0, start = 0;
    for (std::size_t nl = text.find('\n'); ; nl = text.find('\n', start)) {
      longest = std::max(longest, (nl == std::string::npos ? text.size() : nl) - start);
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
    CHECK(longest <= 72);
  }
  CHECK_THAT(run.line("particle(5)"), Catch::Matchers::Contains("id = 5"));
}
