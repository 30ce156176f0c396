-- sim3: Simulation 3 (Sec. 3.4): lower static and dynamic friction (Table 1, row 3).
-- Watch: the first avalanche comes far sooner than in sim1 and many more particles move; with
-- so little dynamic friction few of them stop on the slope: they run out onto the flat ground
-- below it (x > 60) and some off its end.
scenario { name = "sim3", preset = "sim3", horizon = 3000 }

when(function() return state.events > 0 end, function()
  say("first avalanche at t = %.1f, r_u %.3f", events()[1].trigger_time,
      state.mean_pore_pressure_ratio)
end)

every(500, function()
  local moved = 0
  for _, ev in ipairs(events()) do moved = moved + ev.particles end
  say("t = %.0f: %d avalanches, %d particles on the slope, %d have left", clock.rain,
      state.events, state.on_slope, state.left)
end)

require("narrate").events()
