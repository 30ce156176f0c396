// Every ```lua example in docs/lua-api.md and docs/classroom.md runs, and the outcome its text
// promises is asserted: by the example's own assert()s, and by marker comments the test reads:
//   -- (the test runs this to t = T)            on its own grid to rain time T (else: 200 steps
//                                               on a 6 x 6 grid)
//   -- (typed into scenarios/NAME.lua at t = T0) each other line is one ':' line, typed once the
//                                               shipped scenario's rain clock reaches T0
//   -- (the test expects an avalanche)          at least one event by the end
//   -- (the test expects no avalanche)          none
//   -- (the test expects a pause)               the script paused the run
//   -- (the test expects a fork)                a branch() call asked to fork
//   -- (the test expects "TEXT")                a message of the run contains TEXT
#include <algorithm>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>

#include "script_test_support.hpp"

using rainslide::script::Scenario;
using rainslide::script::ScriptError;
using namespace rainslide::script::testing;

namespace {

struct Example {
  int line;  // of the opening fence
  std::string code;
};

std::vector<Example> lua_examples(const std::string& path) {
  std::ifstream in(path);
  std::vector<Example> examples;
  std::string text;
  int number = 0;
  bool inside = false;
  std::size_t indent = 0;  // of the fence: a block inside a list item is indented
  while (std::getline(in, text)) {
    ++number;
    const std::size_t lead = std::min(text.find_first_not_of(' '), text.size());
    const std::string_view fence = std::string_view(text).substr(lead);
    if (!inside && fence == "```lua") {
      inside = true;
      indent = lead;
      examples.push_back({number, ""});
    } else if (inside && fence == "```") {
      inside = false;
    } else if (inside) {
      examples.back().code += text.substr(std::min(indent, lead)) + "\n";
    }
  }
  return examples;
}

// What the marker comments of an example ask for.
struct Markers {
  std::optional<double> until;
  std::optional<std::string> typed_into;  // scenario name
  double typed_at = 0;
  std::vector<std::string> typed;         // the ':' lines
  bool avalanche = false, no_avalanche = false, pause = false, fork = false;
  std::vector<std::string> messages;
};

Markers read_markers(const std::string& code) {
  Markers m;
  std::istringstream in(code);
  std::string line;
  const std::string run_to = "-- (the test runs this to t = ";
  const std::string typed = "-- (typed into scenarios/";
  const std::string says = "-- (the test expects \"";
  while (std::getline(in, line)) {
    if (line.rfind(run_to, 0) == 0) {
      m.until = std::stod(line.substr(run_to.size()));
    } else if (line.rfind(typed, 0) == 0) {
      const auto dot = line.find(".lua at t = ");
      REQUIRE(dot != std::string::npos);
      m.typed_into = line.substr(typed.size(), dot - typed.size());
      m.typed_at = std::stod(line.substr(dot + std::string(".lua at t = ").size()));
    } else if (line == "-- (the test expects an avalanche)") {
      m.avalanche = true;
    } else if (line == "-- (the test expects no avalanche)") {
      m.no_avalanche = true;
    } else if (line == "-- (the test expects a pause)") {
      m.pause = true;
    } else if (line == "-- (the test expects a fork)") {
      m.fork = true;
    } else if (line.rfind(says, 0) == 0) {
      const auto end = line.rfind("\")");
      REQUIRE(end != std::string::npos);
      m.messages.push_back(line.substr(says.size(), end - says.size()));
    } else if (line.rfind("-- (", 0) == 0) {
      FAIL("unknown test marker: " << line);
    } else if (m.typed_into && !line.empty() && line.rfind("--", 0) != 0) {
      m.typed.push_back(line);
    }
  }
  return m;
}

void check_outcome(const Run& run, const Markers& m) {
  if (m.avalanche) CHECK(!run.sim->events().empty());
  if (m.no_avalanche) CHECK(run.sim->events().empty());
  if (m.pause) CHECK(run.pauses > 0);
  if (m.fork) CHECK(run.forks > 0);
  for (const auto& text : m.messages) {
    INFO("messages of the run: " << run.messages.size());
    bool said = false;
    for (const auto& message : run.messages) said = said || message.find(text) != std::string::npos;
    CHECK(said);
    if (!said) {
      for (const auto& message : run.messages) UNSCOPED_INFO(message);
    }
  }
}

// Under the sanitizers a full-size slope runs some 30 times slower: an example that runs
// beyond this rain time is loaded, attached and run for 200 steps there (its memory and
// undefined-behaviour checks), and its promised outcome is asserted by the Release build.
#ifdef RAINSLIDE_SANITIZE_BUILD
constexpr double kLongestHorizon = 300;
#else
constexpr double kLongestHorizon = std::numeric_limits<double>::infinity();
#endif

// Runs every example of one document; returns how many there were.
std::size_t run_examples(const std::string& doc) {
  const auto examples = lua_examples(std::string(RAINSLIDE_SOURCE_DIR) + "/" + doc);
  for (const auto& example : examples) {
    const std::string chunk = doc + ":" + std::to_string(example.line);
    INFO(chunk << "\n" << example.code);
    const Markers m = read_markers(example.code);
    try {
      if (m.typed_into) {
        // As a class would: the shipped scenario at its own size, lines typed at T0.
        REQUIRE(m.until);
        auto scenario = Scenario::load(
            std::string(RAINSLIDE_SOURCE_DIR) + "/scenarios/" + *m.typed_into + ".lua",
            test_options());
        Run run(std::move(scenario));
        if (*m.until > kLongestHorizon) {
          run.steps(200);
          for (const auto& line : m.typed) run.line(line);
          run.steps(200);
          continue;
        }
        run.until(m.typed_at);
        for (const auto& line : m.typed) run.line(line);
        run.until(*m.until);
        CHECK(run.sim->observables().rain_time >= *m.until - 1e-9);
        check_outcome(run, m);
        continue;
      }
      auto scenario = Scenario::load_string(example.code, chunk, test_options());
      auto params = scenario->params();
      if (!m.until) {
        params.grid_nx = std::min(params.grid_nx, 6);  // small and fast; the API is the same
        params.grid_ny = std::min(params.grid_ny, 6);
        Run run(std::move(scenario), params);
        run.steps(200);
        CHECK(run.sim->observables().step > 0);
        check_outcome(run, m);
      } else if (*m.until > kLongestHorizon) {
        Run run(std::move(scenario), params);
        run.steps(200);
        CHECK(run.sim->observables().step == 200);
      } else {
        Run run(std::move(scenario), params);
        run.until(*m.until);
        CHECK(run.sim->observables().rain_time >= *m.until - 1e-9);
        check_outcome(run, m);
      }
    } catch (const ScriptError& e) {
      FAIL(e.what() << "\n" << e.traceback());
    }
  }
  return examples.size();
}

}  // namespace

TEST_CASE("every Lua example in docs/lua-api.md runs and does what its text says") {
  CHECK(run_examples("docs/lua-api.md") >= 25);  // one per API entry at least
}

TEST_CASE("every example of docs/classroom.md runs and does what its text says") {
  CHECK(run_examples("docs/classroom.md") >= 2);
}
