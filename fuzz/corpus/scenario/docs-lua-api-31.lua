-- (the test runs this to t = 150)
-- (the test expects an avalanche)
-- (the test expects "avalanche at t = ")
scenario { name = "short_storm", preset = "sim1", horizon = 400 }
set { slope_angle = 24, initial_saturation = 0.4 }
rain(3)
at(60, function() rain(0); say("rain stopped") end)
on_event("start", function(ev) say("avalanche at t = %.1f", ev.trigger_time) end)
