-- tilt_table: dry sand (no cohesion, no rain) on a table that a lesson tilts one degree at a
-- time, starting at 35 degrees. A steeper slope is all it takes.
-- Watch: nothing moves until tan(slope) exceeds the static friction of the weakest spots
-- (mu_s = 1.15 +- 10 %, so around 46 to 52 degrees); then the first avalanche starts and the
-- lesson pauses the run.
scenario { name = "tilt_table", preset = "sim1", horizon = 200 }

set { cohesion = 0, cohesion_noise = 0, rain_intensity = 0, slope_angle = 35,
      friction_spread = 0.1 }   -- a fairly uniform table top

lesson(function()
  while param("slope_angle") < 60 do
    wait(2)                                  -- give the grains time to respond
    if state.events > 0 then break end
    set { slope_angle = param("slope_angle") + 1 }
  end
  local ev = last_event() or wait_event()
  say("the slope failed at %.0f degrees (tan = %.2f)", param("slope_angle"),
      math.tan(math.rad(param("slope_angle"))))
  say("the first grain to go was particle %d at (%.1f, %.1f)", ev.first_particle, ev.x, ev.y)
  pause()
end)
