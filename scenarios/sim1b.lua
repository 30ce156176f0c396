-- sim1b: Simulation 1 with the rain stopped at t = 20 (paper Sec. 3.2).
-- Watch: no water is added after t = 20 (total water stays flat), so friction stops falling;
-- instead of many small events the paper reports a single large one.
scenario { name = "sim1b", preset = "sim1", horizon = 300 }

at(20, function()
  rain(0)
  say("rain stopped at t = %.2f", clock.rain)
end)

require("narrate").events()
