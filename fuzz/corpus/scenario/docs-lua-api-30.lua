-- (the test runs this to t = 60)
-- (the test expects "rain stopped")
scenario { name = "short_storm", preset = "sim1", horizon = 400 }
set { slope_angle = 24, initial_saturation = 0.4 }
rain(3)
at(60, function() rain(0); say("rain stopped") end)
