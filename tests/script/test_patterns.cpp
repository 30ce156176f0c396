// The sandbox's pattern functions (src/script/pattern_match.cpp) against Lua's own string
// library, and their steps under the instruction budget and the interruption.
#include <lua.hpp>

#include <string>
#include <vector>

#include "script_test_support.hpp"

using rainslide::script::Interrupted;
using rainslide::script::Scenario;
using rainslide::script::ScenarioOptions;
using rainslide::script::ScriptError;
using namespace rainslide::script::testing;

namespace {

// probe(i): case i through find, match, gmatch and gsub, one line per result (error messages
// without their "chunk:line: " prefix, which differs between the two interpreters); nil after
// the last case.
const char* const kProbe = R"lua(
local P = "abc(de)f"
local cases = {
  {"hello world", "o w"}, {"hello", "l+"}, {"hello", "(h)(e)(l+)"}, {"hello", "l*"},
  {"  key = value ", "^%s*(%w+)%s*=%s*(%w+)%s*$"}, {"abc", "b", -1}, {"abc", "b", -10},
  {"abc", "", 10}, {"abc", "", 4}, {"abc", "", 0}, {"a.b", ".", 1, true}, {"a.b", "%.", 1},
  {"THE (quick) fox", "%((%a+)%)"}, {"f(a(b)c)d", "%b()"}, {"f(a(b c)d", "%b()"},
  {"THE (quick) fox", "%f[%a]%a+"}, {"THE (quick) fox", "%f[%A]"}, {"hello hello", "(h%a+) %1"},
  {"x = 10, y = 20", "(%w+) = (%w+)"}, {"[]]", "[]]"}, {"a-b", "[a-]+"}, {"a^b", "[%^b]+"},
  {"abc", "[^a]+"}, {"aaa", "a-b"}, {"aaab", "a-b"}, {"aaab", "^a-$"}, {"aaa", "a?a?a?a?"},
  {"abc", "()b()"}, {"hello", "$"}, {"hel$lo", "l$l"}, {"abc", "^b"}, {"^abc", "^^a"},
  {"abc", "^(a)(b)"}, {"0x1F zz", "%x+"}, {"A1_b2", "[%w_]+"}, {"tab\there", "%s"},
  {"\0a\0", "%z?a"}, {"\0a\0", "\0a"}, {"a\0b", "[\0]"}, {"ab12CD", "%u+"}, {"ab12CD", "[%l%d]+"},
  {"ab12CD", "[A-Z0-9]+"}, {"a.b-c", "%p"}, {"abc", "[b-]"}, {"x", "[]"}, {"abc", "((a)(b))"},
  {"abc", "%"}, {"abc", "[a"}, {"abc", "[^"}, {"abc", "(a"}, {"abc", "a)"}, {"abc", "%1"},
  {"abc", "(a)%2"}, {"abc", "(a%1)"}, {"abc", "%f"}, {"abc", "%fa"}, {"abc", "%b"}, {"abc", "%ba"},
  {"abc", "%0"}, {("a"):rep(300), ("a?"):rep(300)}, {"abc", ("("):rep(40) .. "a" .. (")"):rep(40)},
  {"one two  three", "%a+"}, {"abcabc", "a", 2}, {"hello", "()ll()"}, {"", ""}, {"", "^$"},
  {"key=val; k2=v2", "(%w+)=(%w+)"}, {P, "%b()"}, {"aaa", "a*"}, {"aaa", "a-"}, {"aXbXc", "X"},
}
local out
local function show(...)
  local parts = {}
  for i = 1, select("#", ...) do parts[i] = tostring((select(i, ...))) end
  return "[" .. table.concat(parts, ",") .. "]"
end
local function run(label, f)
  local ok, r = pcall(f)
  if not ok then
    r = tostring(r)
    local colon = r:find(": ", 1, true)
    if colon and r:sub(1, colon):find(":%d+:$") then r = r:sub(colon + 2) end
    r = "error " .. r
  end
  out[#out + 1] = label .. " " .. r
end
local function one_case(i, c)
  local s, p, init, plain = c[1], c[2], c[3], c[4]
  run(i .. " find", function() return show(string.find(s, p, init, plain)) end)
  run(i .. " method", function() return show(s:find(p, init, plain)) end)
  run(i .. " match", function() return show(string.match(s, p, init)) end)
  run(i .. " gmatch", function()
    local all = {}
    for a, b in string.gmatch(s, p, init) do all[#all + 1] = show(a, b) end
    return table.concat(all)
  end)
  run(i .. " gsub", function() return show(string.gsub(s, p, "<%0>")) end)
  run(i .. " gsub1", function() return show(s:gsub(p, "%1", 1)) end)
  run(i .. " gsubf", function()
    return show(string.gsub(s, p, function(a, b) if a == "l" then return nil end return "{" .. tostring(a) .. "}" end))
  end)
  run(i .. " gsubt", function() return show(string.gsub(s, p, { hello = "HI", a = false, b = 7 })) end)
end
local function other_cases()
run("anchored gsub", function() return show(string.gsub("hello hello", "^h", "J")) end)
run("number repl", function() return show(string.gsub("abc", "b", 5)) end)
run("position repl", function() return show(string.gsub("abc", "()b", "%1")) end)
run("escape repl", function() return show(string.gsub("abc", "b", "%%")) end)
run("bad repl %", function() return show(string.gsub("abc", "b", "%")) end)
run("bad repl %x", function() return show(string.gsub("abc", "b", "%x")) end)
run("bad repl %2", function() return show(string.gsub("abc", "(b)", "%2")) end)
run("bad repl type", function() return show(string.gsub("abc", "b", true)) end)
run("bad repl value", function() return show(string.gsub("abc", "b", function() return {} end)) end)
run("max 0", function() return show(string.gsub("abc", "%w", "x", 0)) end)
run("empty matches", function() return show(string.gsub("abc", "%w*", "-")) end)
run("gmatch empty", function()
  local n = 0
  for _ in ("abc"):gmatch("x*") do n = n + 1 end
  return n
end)
run("gmatch anchor", function()
  local all = {}
  for w in ("^a^a"):gmatch("^a") do all[#all + 1] = w end
  return show(table.unpack(all))
end)
run("gmatch init past end", function()
  local n = 0
  for _ in ("abc"):gmatch("", 10) do n = n + 1 end
  return n
end)
end
function probe(i)
  out = {}
  if cases[i] then one_case(i, cases[i]) elseif i == #cases + 1 then other_cases() else return nil end
  return table.concat(out, "\n")
end
)lua";

// Lua's own answers: probe(1), probe(2) ... until nil.
std::vector<std::string> real_lua_answers() {
  lua_State* L = luaL_newstate();
  luaL_openlibs(L);
  std::vector<std::string> answers;
  if (luaL_dostring(L, kProbe) != LUA_OK) {
    answers.push_back(std::string("(probe failed) ") + lua_tostring(L, -1));
    lua_close(L);
    return answers;
  }
  for (int i = 1;; ++i) {
    lua_getglobal(L, "probe");
    lua_pushinteger(L, i);
    if (lua_pcall(L, 1, 1, 0) != LUA_OK || !lua_isstring(L, -1)) break;
    answers.emplace_back(lua_tostring(L, -1));
    lua_pop(L, 1);
  }
  lua_close(L);
  return answers;
}

// The tests' interrupt_requested(): true from the polls_left-th poll on (the sandbox polls at
// each allocation and every 1000 instructions or pattern steps).
int g_polls_left = -1;  // < 0: never
bool interrupt_requested() {
  if (g_polls_left < 0) return false;
  if (g_polls_left > 0) --g_polls_left;
  return g_polls_left == 0;
}

}  // namespace

TEST_CASE("find - match - gmatch and gsub give Lua's own results and errors") {
  Run run(std::string(kSmall) + kProbe);
  const std::vector<std::string> expected = real_lua_answers();
  REQUIRE(expected.size() > 60);  // the probe ran in real Lua
  CHECK(expected[0].rfind("1 find [5,7]", 0) == 0);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    INFO("case " << i + 1);
    CHECK(run.line("probe(" + std::to_string(i + 1) + ")") == expected[i]);
  }
  CHECK(run.line("probe(" + std::to_string(expected.size() + 1) + ")") == "nil");
}

TEST_CASE("a backtracking pattern ends with the instruction budget - pcall cannot keep it") {
  // Lua's own matcher would take years here (about n^7 / 7! steps), outside the budget.
  const char* const calls[] = {
      "string.find(s, '.-.-.-.-.-.-.-b')",
      "s:match('.-.-.-.-.-.-.-b')",
      "for w in s:gmatch('.-.-.-.-.-.-.-b') do end",
      "s:gsub('.-.-.-.-.-.-.-b', 'x')",
      "pcall(string.find, s, '.-.-.-.-.-.-.-b'); x = 1",
      "string.find(s, ('a'):rep(5000) .. 'b', 1, true)",  // plain: n * m byte comparisons
  };
  for (const char* call : calls) {
    INFO(call);
    const ScriptError e = load_error(std::string("local s = string.rep('a', 1e5)\n") + call + "\n");
    CHECK(e.file() == "scenarios/x.lua");
    CHECK(e.line() == 2);
    CHECK(e.message().rfind("instruction budget exceeded", 0) == 0);
  }
  // The same patterns on subjects they fit stay usable.
  Run run(std::string(kSmall) + "s = string.rep('a', 20) .. 'b'");
  CHECK(run.line("string.find(s, '.-.-.-.-.-.-.-b')") == "1\t21");
  CHECK(run.line("select(2, s:gsub('a', 'x'))") == "20");
}

TEST_CASE("an interruption ends a running loop or pattern with Interrupted - not a ScriptError") {
  auto options = test_options();
  options.instruction_budget = 200'000'000;  // the interruption comes first (1000 instructions)
  options.interrupt_requested = interrupt_requested;
  for (const char* code : {"local x = 0\nwhile true do x = x + 1 end\n",
                           "local s = ('a'):rep(1e5)\nlocal ok = pcall(string.find, s, '.-.-.-.-.-.-.-b')\n"}) {
    INFO(code);
    std::string what;
    g_polls_left = 1000;  // well inside the loop or the match
    try {
      Scenario::load_string(code, "scenarios/x.lua", options);
    } catch (const Interrupted& e) {
      what = e.what();
    }
    CHECK(what.rfind("scenarios/x.lua:2: interrupted (SIGINT or SIGTERM)", 0) == 0);
  }
  // In a step's callback: after_step throws it; the scenario loaded while no signal had come.
  g_polls_left = -1;
  Run run(std::string(kSmall) + "on_step(function() local x = 0 while true do x = x + 1 end end)",
          "scenarios/x.lua", [] {
            auto o = test_options();
            o.instruction_budget = 200'000'000;
            o.interrupt_requested = interrupt_requested;
            return o;
          }());
  run.sim->step();
  g_polls_left = 0;
  CHECK_THROWS_AS(run.scenario->after_step(*run.sim), Interrupted);
  g_polls_left = -1;
}
