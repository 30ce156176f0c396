// The Lua half of the scenario API: small functions clearer in Lua than in C.
#include "script/prelude.hpp"

namespace rainslide::script {

const char* const kPrelude = R"lua(
local api, raw = ...
local string, table, math, coroutine = api.string, api.table, api.math, api.coroutine
local type, tostring, select, error, ipairs, next, rawget, getmetatable, setmetatable =
      type, tostring, select, error, ipairs, next, rawget, getmetatable, setmetatable
local format, rep, concat, sort = string.format, string.rep, table.concat, table.sort
local raw_pcall, raw_xpcall, raw_pairs = pcall, xpcall, pairs
local co_resume, co_close = coroutine.resume, coroutine.close
local fatal, raw_say, phase = raw.fatal, raw.say, raw.phase
local at, rain = api.at, api.rain
local floor, huge = math.floor, math.huge

-- A spent instruction budget or memory cap must end the callback: pcall may not swallow it.
local function rethrow_fatal(ok, ...)
  if not ok then
    local message = fatal()
    if message then error(message, 0) end
    if ... == "not enough memory" then error("not enough memory", 0) end
  end
  return ok, ...
end
api.pcall = function(f, ...) return rethrow_fatal(raw_pcall(f, ...)) end
api.xpcall = function(f, handler, ...) return rethrow_fatal(raw_xpcall(f, handler, ...)) end
api.coroutine.resume = function(co, ...) return rethrow_fatal(co_resume(co, ...)) end
api.coroutine.close = function(co) return rethrow_fatal(co_close(co)) end

-- pairs in a reproducible order: numbers, then strings, then booleans (hash order changes
-- from run to run). Keys of other types come last, in no defined order.
local rank = { number = 1, string = 2, boolean = 3 }
local function key_less(a, b)
  local ta, tb = type(a), type(b)
  if ta ~= tb then
    local ra, rb = rank[ta] or 4, rank[tb] or 4
    if ra ~= rb then return ra < rb end
    return ta < tb
  end
  if ta == "number" or ta == "string" then return a < b end
  if ta == "boolean" then return (not a) and b end
  return false
end
api.pairs = function(t)
  local mt = getmetatable(t)
  if type(t) ~= "table" or (type(mt) == "table" and rawget(mt, "__pairs")) then
    return raw_pairs(t)
  end
  local keys, n = {}, 0
  for k in next, t do n = n + 1; keys[n] = k end
  sort(keys, key_less)
  local i = 0
  return function()
    while true do
      i = i + 1
      local k = keys[i]
      if k == nil then return nil end
      local v = rawget(t, k)
      if v ~= nil then return k, v end
    end
  end, t, nil
end

-- say("t = %.1f", clock.rain): a message for the viewer; with arguments it is string.format.
api.say = function(message, ...)
  if select("#", ...) > 0 then
    local ok, text = raw_pcall(format, message, ...)
    if not ok then
      rethrow_fatal(ok, text)
      error("say: " .. tostring(text), 2)
    end
    message = text
  else
    message = tostring(message)
  end
  raw_say(message)
end

-- print(...): like Lua's, but to the viewer.
api.print = function(...)
  local parts = {}
  for i = 1, select("#", ...) do parts[i] = tostring((select(i, ...))) end
  raw_say(concat(parts, "\t"))
end

-- hyetograph{ {0, 1}, {20, 0} }: rain intensity as a step function of the rain clock.
api.hyetograph = function(rows)
  if type(rows) ~= "table" then
    error("hyetograph: expected a table of {time, intensity} pairs, e.g. hyetograph{ {0, 1}, {20, 0} }", 2)
  end
  local last = -huge
  for i, row in ipairs(rows) do
    if type(row) ~= "table" or type(row[1]) ~= "number" or type(row[2]) ~= "number" then
      error(format("hyetograph: entry %d must be {time, intensity}, two numbers", i), 2)
    end
    if row[1] ~= row[1] or row[1] == huge or row[1] == -huge then
      error(format("hyetograph: entry %d: time %g must be a finite number", i, row[1]), 2)
    end
    if row[1] < last then
      error(format("hyetograph: times must not decrease (entry %d: %g after %g)", i, row[1], last), 2)
    end
    if not (row[2] >= 0) then
      error(format("hyetograph: entry %d: intensity %g must be >= 0", i, row[2]), 2)
    end
    last = row[1]
  end
  local setup = phase() == "setup"
  for _, row in ipairs(rows) do
    local time, intensity = row[1], row[2]
    if time <= 0 and setup then
      rain(intensity)
    else
      at(time, function() rain(intensity) end)
    end
  end
end

-- callbacks(): the list gets a readable form for the ':' line, one callback per line.
local raw_callbacks = api.callbacks
local callbacks_mt = { __tostring = function(list)
  if #list == 0 then return "no callbacks registered" end
  local lines = { format("%d callback%s (kind, defined at, state):", #list, #list == 1 and "" or "s") }
  for i, cb in ipairs(list) do
    local line = format("  %s  %s  %s", cb.kind, cb.where, cb.state)
    if cb.error then line = line .. ": " .. cb.error end
    lines[i + 1] = line
  end
  return concat(lines, "\n")
end }
api.callbacks = function() return setmetatable(raw_callbacks(), callbacks_mt) end

-- The ':' line shows values like a REPL: tables shallowly, keys sorted; records (tables with
-- names as keys, the state object) as "name = value" pairs, a few to a line, so that a
-- particle or the state reads as a short block rather than one line filling the log.
local state_object, clock_object, raw_fields = api.state, api.clock, raw.fields
local kMaxItems, kLineWidth = 40, 72
local show
local function number_text(v, nested)
  if v ~= floor(v) or v ~= v then return format(nested and "%.6g" or "%.10g", v) end
  return tostring(v)
end
-- pairs: a list of {key text, value text}; several to a line, up to kLineWidth.
local function show_pairs(pairs)
  local lines, line = {}, ""
  for _, p in ipairs(pairs) do
    local item = p[1] .. " = " .. p[2]
    if line ~= "" and #line + 2 + #item > kLineWidth then
      lines[#lines + 1] = line
      line = item
    else
      line = line == "" and item or line .. ", " .. item
    end
  end
  if line ~= "" then lines[#lines + 1] = line end
  return concat(lines, "\n")
end
local function show_table(t, depth)
  if depth > 1 then return "{...}" end
  local mt = getmetatable(t)
  if type(mt) == "table" and rawget(mt, "__tostring") then return tostring(t) end
  local parts, named, n = {}, {}, 0
  local length = #t
  for i = 1, length do
    n = n + 1
    if n > kMaxItems then parts[n] = "..."; break end
    parts[n] = show(t[i], depth + 1, true)
  end
  if n <= kMaxItems then
    for k, v in api.pairs(t) do
      if not (type(k) == "number" and k >= 1 and k <= length and floor(k) == k) then
        n = n + 1
        if n > kMaxItems then named[#named + 1] = { "...", "" }; break end
        local key = type(k) == "string" and k:match("^[%a_][%w_]*$") and k or "[" .. show(k, depth + 1, true) .. "]"
        named[#named + 1] = { key, show(v, depth + 1, true) }
      end
    end
  end
  if depth == 0 and length == 0 and #named > 4 then return show_pairs(named) end
  for _, p in ipairs(named) do parts[#parts + 1] = p[2] == "" and p[1] or p[1] .. " = " .. p[2] end
  return "{" .. concat(parts, ", ") .. "}"
end
show = function(v, depth, nested)
  local tv = type(v)
  if v == state_object or v == clock_object then
    local named = {}
    for i, p in ipairs(raw_fields(v == state_object and "state" or "clock")) do
      named[i] = { p[1], show(p[2], depth + 1, true) }
    end
    return show_pairs(named)
  end
  if tv == "table" then return show_table(v, depth) end
  if tv == "string" then return nested and format("%q", v) or v end
  if tv == "number" then return number_text(v, nested) end
  return tostring(v)
end
return function(...)
  local parts = {}
  for i = 1, select("#", ...) do parts[i] = show((select(i, ...)), 0, false) end
  return concat(parts, "\t")
end
)lua";

}  // namespace rainslide::script
