// Scripts are untrusted: escapes must fail, run-away code must end with a clear ScriptError.
#include <chrono>
#include <filesystem>
#include <fstream>

#include "script_test_support.hpp"

using rainslide::script::Scenario;
using rainslide::script::ScenarioOptions;
using rainslide::script::ScriptError;
using namespace rainslide::script::testing;

namespace {

// The message of running `code` at the top level ("" when it succeeds).
std::string top_level_error(const std::string& code, ScenarioOptions options = test_options()) {
  try {
    Scenario::load_string(code, "scenarios/x.lua", options);
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("no io - os - debug - package - dofile - loadfile or string.dump") {
  for (const char* name : {"io", "os", "debug", "package", "dofile", "loadfile", "warn"}) {
    INFO(name);
    CHECK(top_level_error(std::string("assert(") + name + " == nil)").empty());
  }
  CHECK(top_level_error("assert(string.dump == nil and (''):len() == 0 and ('').dump == nil)").empty());
  CHECK(top_level_error("os.execute('touch /tmp/rainslide_pwned')") ==
        "scenarios/x.lua:1: attempt to index a nil value (global 'os')");
  CHECK(top_level_error("io.open('/etc/passwd')") ==
        "scenarios/x.lua:1: attempt to index a nil value (global 'io')");
  CHECK(!std::filesystem::exists("/tmp/rainslide_pwned"));
}

TEST_CASE("require finds only Lua modules in the two folders") {
  CHECK(top_level_error("require 'os'").rfind("scenarios/x.lua:1: module 'os' not found", 0) == 0);
  CHECK(top_level_error("require '../etc/passwd'") ==
        "scenarios/x.lua:1: require: '../etc/passwd' is not a module name (letters, digits, '_' and '.')");
  CHECK(top_level_error("require '/etc/passwd'").find("is not a module name") != std::string::npos);
  CHECK(top_level_error("package.loadlib('x', 'y')") ==
        "scenarios/x.lua:1: attempt to index a nil value (global 'package')");
}

TEST_CASE("a module that requires itself is reported - not a stack overflow") {
  const auto dir = std::filesystem::temp_directory_path() / "rainslide_script_test_modules";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "loop.lua") << "return require 'loop'\n";
  auto options = test_options();
  std::string message;
  try {
    Scenario::load_string("require 'loop'", (dir / "s.lua").string(), options);
  } catch (const ScriptError& e) {
    message = e.what();
  }
  CHECK(message.find("loop.lua:1: require: module 'loop' requires itself") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("load accepts text only and binds the scenario's environment") {
  CHECK(top_level_error("assert(load('return 1 + 1')() == 2)").empty());
  CHECK(top_level_error("local f = load('return scenario'); assert(f() ~= nil)").empty());
  CHECK(top_level_error("load('\\27Lua...', 'x', 'b')") ==
        "scenarios/x.lua:1: load: only text chunks (mode \"t\") are allowed in scenarios");
  // A binary chunk given as text is refused by Lua itself.
  CHECK(top_level_error("local f, err = load('\\27LuaT\\0'); assert(f == nil); error(err, 0)")
            .find("attempt to load a binary chunk") != std::string::npos);
}

TEST_CASE("API objects are read-only and their metatables locked") {
  CHECK(top_level_error("state.kinetic_energy = 1") ==
        "scenarios/x.lua:1: state is read-only (cannot set 'kinetic_energy')");
  CHECK(top_level_error("export.csv = print") ==
        "scenarios/x.lua:1: export is read-only (cannot set 'csv')");
  CHECK(top_level_error("assert(getmetatable(clock) == 'locked')").empty());
  CHECK(top_level_error("setmetatable(clock, {})").find("bad argument #1 to 'setmetatable'") !=
        std::string::npos);
  CHECK(top_level_error("rawset(state, 'x', 1)").find("bad argument #1 to 'rawset'") !=
        std::string::npos);
  CHECK(top_level_error("setmetatable(_ENV, nil)") ==
        "scenarios/x.lua:1: cannot change a protected metatable");
  CHECK(top_level_error("assert(getmetatable('') == 'locked')").empty());
  CHECK(top_level_error("at = 5") ==
        "scenarios/x.lua:1: cannot assign to 'at': it is part of the scenario API (use a local or "
        "another name)");
  // Changing a library copy does not break the API written on top of it.
  CHECK(top_level_error("string.format = nil; say('%d', 3)").empty());
}

TEST_CASE("collectgarbage only counts") {
  CHECK(top_level_error("assert(collectgarbage('count') > 0)").empty());
  for (const char* option : {"", "'collect'", "'stop'", "'step'", "'generational'", "'setpause'"}) {
    INFO(option);
    CHECK(top_level_error(std::string("collectgarbage(") + option + ")") ==
          "scenarios/x.lua:1: collectgarbage: only collectgarbage(\"count\") is available in "
          "scenarios");
  }
}

TEST_CASE("an endless loop ends with the instruction budget - at its line") {
  const auto start = std::chrono::steady_clock::now();
  const ScriptError e = load_error("local n = 0\nwhile true do\n  n = n + 1\nend\n");
  CHECK(e.file() == "scenarios/x.lua");
  CHECK((e.line() == 2 || e.line() == 3));
  CHECK(e.message().rfind("instruction budget exceeded", 0) == 0);
  CHECK(e.traceback().find("stack traceback:") == 0);
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
}

TEST_CASE("pcall cannot swallow the instruction budget") {
  const ScriptError e =
      load_error("while true do\n  pcall(function() while true do end end)\nend\n");
  CHECK(e.message().rfind("instruction budget exceeded", 0) == 0);
  const ScriptError e2 = load_error(
      "local co = coroutine.create(function() while true do end end)\n"
      "while true do coroutine.resume(co) end\n");
  CHECK(e2.message().rfind("instruction budget exceeded", 0) == 0);
}

TEST_CASE("the budget is per callback: each at() gets a fresh one") {
  auto options = test_options();
  options.instruction_budget = 200000;
  // Each callback uses about 60% of the budget; together they would exceed it.
  Run run(std::string(kSmall) + R"(
for k = 1, 5 do at(0.01 * k, function() local s = 0 for i = 1, 30000 do s = s + i end end) end
)", "s.lua", options);
  CHECK_NOTHROW(run.steps(6));
}

TEST_CASE("an endless loop in a callback names the callback's line") {
  const ScriptError e = run_error(std::string(kSmall) +
                                  "at(0.02, function()\n  while true do end\nend)\n");
  CHECK(e.file() == "scenarios/x.lua");
  CHECK(e.line() == 3);
  CHECK(e.message().rfind("instruction budget exceeded", 0) == 0);
}

TEST_CASE("deep recursion ends with a stack overflow error") {
  const ScriptError e = load_error("local function f(n)\n  return 1 + f(n + 1)\nend\nf(1)\n");
  CHECK(e.file() == "scenarios/x.lua");
  CHECK(e.line() == 2);
  // Whichever limit comes first: Lua's stack (about 200000 frames) or the memory cap.
  const bool stack = e.message().find("stack overflow") != std::string::npos;
  const bool memory = e.message().rfind("memory limit of 16 MiB exceeded", 0) == 0;
  CHECK((stack || memory));
  CHECK(e.traceback().find("scenarios/x.lua:2: in upvalue 'f'") != std::string::npos);
}

TEST_CASE("a memory bomb hits the cap with a clear error at its line") {
  auto options = test_options();
  options.instruction_budget = 1'000'000'000;
  const ScriptError e = load_error(
      "local t = {}\nfor i = 1, 1e9 do\n  t[i] = string.rep('x', 1000) .. i\nend\n", "scenarios/x.lua",
      options);
  CHECK(e.file() == "scenarios/x.lua");
  CHECK(e.line() == 3);
  CHECK(e.message().rfind("memory limit of 16 MiB exceeded", 0) == 0);
  const ScriptError big = load_error("local s = string.rep('x', 1 << 30)\n");
  CHECK(big.line() == 1);
  CHECK(big.message().rfind("memory limit", 0) == 0);
  // Caught by pcall, it still ends the script.
  const ScriptError caught =
      load_error("local ok = pcall(string.rep, 'x', 1 << 30)\nsay('survived')\n");
  CHECK(caught.message().rfind("memory limit", 0) == 0);
}

TEST_CASE("after a failed callback the scenario keeps working") {
  Run run(std::string(kSmall) + R"(
at(0.01, function() error("boom") end)
at(0.03, function() say("later") end))", "scenarios/x.lua");
  CHECK_THROWS_AS(run.steps(1), ScriptError);
  run.steps(3);
  CHECK(run.messages == std::vector<std::string>{"later"});
}

TEST_CASE("string metatable and pattern functions stay usable") {
  CHECK(top_level_error("assert(('abc'):upper() == 'ABC' and ('a,b'):find(',') == 2)").empty());
  CHECK(top_level_error("assert(utf8.len('h\\u{e9}') == 2 and table.concat({1, 2}, '-') == '1-2')").empty());
}

TEST_CASE("long C calls the budget cannot reach are bounded or refused") {
  // string.rep loops n times even for an empty result; a result past the memory cap is the cap's
  // error before it is built (pcall cannot keep it), as a method call too.
  CHECK(top_level_error("assert(string.rep('', 1 << 62) == '' and (''):rep(1 << 62) == '')").empty());
  CHECK(top_level_error("assert(string.rep('ab', 3, ',') == 'ab,ab,ab' and ('x'):rep(3) == 'xxx')").empty());
  CHECK(top_level_error("assert(string.rep('', 3, '-') == '--')").empty());
  CHECK(top_level_error("local s = ('x'):rep(1 << 40)").find("memory limit of") != std::string::npos);
  CHECK(top_level_error("local ok = pcall(string.rep, '', 1 << 40, 'ab')").find("memory limit of") !=
        std::string::npos);
  // table.move copies in C: a count beyond its bound is refused, a normal move works.
  CHECK(top_level_error("table.move({}, 1, 1e15, 2)").find("table.move: 1000000000000000 elements to move, at most 4194304") !=
        std::string::npos);
  CHECK(top_level_error("table.move({}, math.mininteger, math.maxinteger, 1)").find("table.move:") !=
        std::string::npos);
  CHECK(top_level_error("local t = table.move({1, 2, 3}, 1, 3, 2); assert(t[4] == 3 and t[2] == 1)").empty());
  // Finalizers run with hooks off: refused; other metatables work.
  CHECK(top_level_error("setmetatable({}, { __gc = function() while true do end end })")
            .find("setmetatable: __gc finalizers are not allowed") != std::string::npos);
  CHECK(top_level_error("local t = setmetatable({}, { __index = function() return 7 end }); assert(t.x == 7)").empty());
  // load(reader): the reader would run where the budget's error is swallowed.
  CHECK(top_level_error("load(function() while true do end end)").find("load: only a string chunk") !=
        std::string::npos);
  CHECK(top_level_error("assert(load('return 1 + 1')() == 2)").empty());
}

TEST_CASE("every() with an interval shorter than a step runs once a step and returns") {
  Run run(std::string(kSmall) + R"(
n = 0
every(1e-300, function() n = n + 1 end)
every(1e-12, function() end)
)");
  run.steps(10);
  CHECK(run.line("n") == "10");
}

TEST_CASE("an error the prelude raises for a script call names the script's line") {
  // hyetograph's own check, and a C function (rain) it calls for the script.
  const ScriptError nan = load_error("local x = 1\nhyetograph { {0/0, 1} }\n");
  CHECK(nan.file() == "scenarios/x.lua");
  CHECK(nan.line() == 2);
  CHECK(nan.message().find("hyetograph: entry 1: time") == 0);
  CHECK(nan.message().find("must be a finite number") != std::string::npos);
  const ScriptError strong = load_error("local x = 1\n\nhyetograph { {0, 2000} }\n");
  CHECK(strong.file() == "scenarios/x.lua");
  CHECK(strong.line() == 3);
  CHECK(strong.message().find("rain_intensity") != std::string::npos);
}

TEST_CASE("what a callback allocates or has the library do counts against its budget") {
  // A few instructions a pass, each building a megabyte in C: before, 1e9 passes ran for days
  // inside a budget of instructions alone.
  for (const char* code : {"for i = 1, 1e9 do local s = string.rep('x', 1e6) end",
                           "local big = ('x'):rep(1e6)\nfor i = 1, 1e9 do local s = big .. i end",
                           "while true do pcall(string.rep, 'x', 1e6) end",
                           "local t = {('x'):rep(1e5)}\nfor i = 1, 1e9 do local s = table.concat(t, '', 1, 1) .. i end"}) {
    INFO(code);
    const std::string message = top_level_error(code);
    CHECK(message.rfind("scenarios/x.lua:", 0) == 0);
    CHECK(message.find("instruction budget exceeded") != std::string::npos);
  }
  // Sorting, shifting and parsing in C are charged before they start (a budget of 5e6 here).
  for (const char* code : {"local t = {} for i = 1, 2e5 do t[i] = -i end\ntable.sort(t)",
                           "local t = {} for i = 1, 1e5 do t[i] = i end\n"
                           "for i = 1, 1e9 do table.insert(t, 1, i); table.remove(t, 1) end",
                           "local s = ('x = 1 '):rep(2e5)\nload(s)"}) {
    INFO(code);
    const std::string message = top_level_error(code);
    CHECK(message.rfind("scenarios/x.lua:2: instruction budget exceeded", 0) == 0);
  }
  // Ordinary work stays far inside it: 10 000 small tables and strings, a sort of 1000, a
  // thousand inserts at the front.
  CHECK(top_level_error("local t = {} for i = 1, 10000 do t[i] = { tostring(i) } end").empty());
  CHECK(top_level_error("local t = {} for i = 1, 1000 do t[i] = -i end\ntable.sort(t)\n"
                        "assert(t[1] == -1000 and t[1000] == -1)\n"
                        "for i = 1, 1000 do table.insert(t, 1, i) end\n"
                        "assert(#t == 2000 and table.remove(t, 1) == 1000 and table.remove(t) == -1)").empty());
}
