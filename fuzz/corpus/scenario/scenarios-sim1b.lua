-- sim1b: Simulation 1 with the rain stopped at t = 20 (paper Sec. 3.2), told as it happens.
-- Watch: after the rain stops the soil drains, yet the pore pressure at the sliding surface
-- keeps rising for hundreds of seconds: the water is still on its way down. The slope is at its
-- weakest long after the storm, then drains back to safety. Twenty seconds of rain are not enough
-- to fail it: nothing moves. (The paper reports one large event at t = 20; in its equations and
-- in ours, stopping the rain cannot start one: docs/reproduction.md.)
scenario { name = "sim1b", preset = "sim1b", horizon = 3000 }

local narrate = require "narrate"
narrate.events()

local peak, peak_time, weakest, weakest_time = 0, 0, math.huge, 0
local peak_told = false

at(20, function()
  say("the rain has stopped (t = %.0f): the soil is %.0f %% full, r_u is only %.3f",
      clock.rain, 100 * state.mean_saturation, state.mean_pore_pressure_ratio)
end)

on_step(function()
  if clock.rain <= 20 then return end
  local r_u, fs = state.mean_pore_pressure_ratio, state.min_factor_of_safety
  if r_u > peak then peak, peak_time = r_u, clock.rain end
  if fs < weakest then weakest, weakest_time = fs, clock.rain end
  if not peak_told and r_u < peak * 0.98 then
    peak_told = true
    say("the pore pressure peaked at t = %.0f, %.0f s after the rain stopped: r_u %.3f", peak_time,
        peak_time - 20, peak)
    say("the weakest ground came to FS %.3f at t = %.0f: %s", weakest, weakest_time,
        weakest < 1 and "below 1, it fails" or "above 1, the slope holds")
  end
end)

at(3000, function()
  say("t = %.0f: the soil has drained to %.0f %% full; smallest FS back up to %.3f; %d avalanches",
      clock.rain, 100 * state.mean_saturation, state.min_factor_of_safety, state.events)
end)
