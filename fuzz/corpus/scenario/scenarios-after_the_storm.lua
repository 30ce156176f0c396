-- after_the_storm: the slope fails after the rain has stopped.
-- The rain falls until the weakest ground is close to failing (smallest infinite-slope factor
-- of safety 1.01), then stops. Watch: the soil starts to drain at once, but the water already
-- in it is still on its way down to the sliding surface: r_u keeps rising, the factor of safety
-- keeps falling, and avalanches start minutes after the storm. Then the slope drains back to
-- safety. (Iverson 2000: the pore pressure at the sliding surface peaks after the storm.)
scenario { name = "after_the_storm", preset = "sim1", horizon = 3000 }

local narrate = require "narrate"
narrate.events()
narrate.water(250)

local stopped_at
when(function() return state.min_factor_of_safety < 1.01 end, function()
  rain(0)
  stopped_at = clock.rain
  say("the rain stops at t = %.0f: smallest FS %.3f, r_u %.3f; nothing has moved yet",
      clock.rain, state.min_factor_of_safety, state.mean_pore_pressure_ratio)
end)

on_event("start", function(ev)
  if stopped_at then
    say("avalanche %d: %.0f s after the rain stopped", ev.id, ev.trigger_time - stopped_at)
  end
end)
