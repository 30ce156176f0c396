-- sim3: Simulation 3 (Sec. 3.4): lower static and dynamic friction (Table 1, row 3).
-- Watch: particles start moving sooner than in sim1, and more of them move per event.
scenario { name = "sim3", preset = "sim3", horizon = 3000 }

when(function() return state.events > 0 end, function()
  say("first avalanche at t = %.1f, static friction now %.3f", events()[1].trigger_time,
      state.static_friction)
end)

require("narrate").events()
