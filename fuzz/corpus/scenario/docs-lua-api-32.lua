-- (the test runs this to t = 150)
-- (the test expects "no: particle ")
-- (the test expects a pause)
scenario { name = "short_storm", preset = "sim1", horizon = 400 }
set { slope_angle = 24, initial_saturation = 0.4 }
rain(3)
lesson(function()
  wait_until(60)
  rain(0)
  say("the rain has stopped; will the slope hold?")
  assert(state.events == 0)  -- nothing has moved during the storm
  local ev = wait_event()
  assert(ev.trigger_time > 60)  -- after the rain
  say("no: particle %d went first, %.0f s after the rain stopped", ev.first_particle,
      ev.trigger_time - 60)
  pause()
end)
