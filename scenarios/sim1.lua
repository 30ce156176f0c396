-- sim1: Simulation 1 of the paper (Table 1, Sec. 3.1): steady rain on a 50 x 50 grid.
-- Watch: the kinetic energy comes in bursts (stick-slip); avalanches of many sizes start once
-- rain has made the grains heavy and lubricated the surface (friction falls as in Eq. 9).
scenario { name = "sim1", preset = "sim1", horizon = 3000 }

require("narrate").events()

every(500, function()
  say("t = %.0f: %d avalanches so far, mean static friction %.3f, water %.3g",
      clock.rain, state.events, state.mean_static_friction, state.total_water)
end)
