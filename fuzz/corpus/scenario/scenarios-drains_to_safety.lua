-- drains_to_safety: the same slope as after_the_storm, with the rain stopped a little earlier.
-- The rain stops when the smallest infinite-slope factor of safety is 1.08. Watch: for a while
-- the factor of safety keeps falling (the water is still reaching the sliding surface), then it
-- turns and climbs back as the soil drains. The slope came close and held: nothing moves.
scenario { name = "drains_to_safety", preset = "sim1", horizon = 3000 }

local narrate = require "narrate"
narrate.events()
narrate.water(250)

local stopped_at, at_stop, lowest, lowest_time
when(function() return state.min_factor_of_safety < 1.08 end, function()
  rain(0)
  stopped_at, at_stop = clock.rain, state.min_factor_of_safety
  lowest, lowest_time = at_stop, clock.rain
  say("the rain stops at t = %.0f: smallest FS %.3f", clock.rain, at_stop)
end)

on_step(function()
  if not stopped_at then return end
  local fs = state.min_factor_of_safety
  if fs < lowest then lowest, lowest_time = fs, clock.rain end
end)

at(3000, function()
  say("the smallest FS kept falling after the rain, to %.3f at t = %.0f (%.0f s later); " ..
      "now it is %.3f: drained back to safety", lowest, lowest_time, lowest_time - stopped_at,
      state.min_factor_of_safety)
end)
