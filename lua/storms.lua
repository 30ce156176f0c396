-- storms: rain schedules for scenarios. Each function returns a hyetograph table
-- { {time, intensity}, ... } (rain clock) that you pass to hyetograph(...).
--
--   local storms = require "storms"
--   hyetograph(storms.storm{ start = 10, duration = 30, intensity = 2 })

local storms = {}

-- One storm: dry until `start`, then `intensity` for `duration`, then dry again.
function storms.storm(options)
  local start = options.start or 0
  assert(options.duration and options.duration > 0, "storms.storm: give a duration > 0")
  assert(options.intensity and options.intensity >= 0, "storms.storm: give an intensity >= 0")
  return { {0, 0}, {start, options.intensity}, {start + options.duration, 0} }
end

-- `count` pulses of rain of `duration`, separated by dry spells of `gap`.
function storms.pulses(options)
  local start, count = options.start or 0, options.count or 3
  local duration, gap = options.duration, options.gap
  assert(duration and duration > 0, "storms.pulses: give a duration > 0")
  assert(gap and gap >= 0, "storms.pulses: give a gap >= 0")
  local rows = { {0, 0} }
  for k = 0, count - 1 do
    local begins = start + k * (duration + gap)
    rows[#rows + 1] = { begins, options.intensity or 1 }
    rows[#rows + 1] = { begins + duration, 0 }
  end
  return rows
end

-- A constant light rain from `start` on.
function storms.drizzle(options)
  options = options or {}
  return { {0, 0}, {options.start or 0, options.intensity or 0.2} }
end

return storms
