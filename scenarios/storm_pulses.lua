-- storm_pulses: rain that comes in three bursts with dry spells in between (lua/storms.lua).
-- Watch: the total water rises during each burst and stays flat in the dry spells; friction
-- falls only while it rains, so avalanches cluster in and just after the bursts.
scenario { name = "storm_pulses", preset = "sim1", horizon = 1200 }

local storms = require "storms"
hyetograph(storms.pulses{ start = 0, count = 3, duration = 150, gap = 200, intensity = 2 })

every(50, function()
  say("t = %4.0f  rain %.1f  water %.3g  avalanches %d", clock.rain, param("rain_intensity"),
      state.total_water, state.events)
end)
