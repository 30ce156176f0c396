-- sim2: Simulation 2 (Sec. 3.3): like Simulation 1 but with cohesion c' = 1 + eps.
-- Watch: the same kind of avalanches as sim1, only much later (time dilatation): compare
-- the time of the first avalanche with sim1's.
scenario { name = "sim2", preset = "sim2", horizon = 7500 }

when(function() return state.events > 0 end, function()
  say("first avalanche at t = %.1f (cohesion %.2f)", events()[1].trigger_time, param("cohesion"))
end)

require("narrate").events()
