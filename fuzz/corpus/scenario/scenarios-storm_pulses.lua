-- storm_pulses: rain in four bursts of 300 s with dry spells of 200 s between (lua/storms.lua).
-- Watch: the soil fills in each burst and drains in each dry spell, while the pore pressure at
-- the sliding surface lags behind and builds up from storm to storm: a storm that the dry slope
-- shrugged off fails it once earlier storms have wetted it (antecedent rain).
scenario { name = "storm_pulses", preset = "sim1", horizon = 2200 }

local storms = require "storms"
hyetograph(storms.pulses{ start = 0, count = 4, duration = 300, gap = 200, intensity = 1 })

every(100, function()
  say("t = %4.0f  rain %.0f  soil %3.0f %% full  r_u %.3f  smallest FS %.3f  avalanches %d",
      clock.rain, param("rain_intensity"), 100 * state.mean_saturation,
      state.mean_pore_pressure_ratio, state.min_factor_of_safety, state.events)
end)

-- Storm k rains over [500 (k - 1), 500 (k - 1) + 300).
on_event("start", function(ev)
  local storm = math.floor(ev.trigger_time / 500) + 1
  local during = ev.trigger_time % 500 < 300
  say("avalanche %d at t = %.0f, %s storm %d", ev.id, ev.trigger_time,
      during and "during" or "after", storm)
end)
