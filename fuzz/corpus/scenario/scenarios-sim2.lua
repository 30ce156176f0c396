-- sim2: Simulation 2 (Sec. 3.3): like Simulation 1 but with cohesion c' = 1 + eps.
-- Watch: c' = 1 dyn is eight times the weight of a saturated block (0.13 dyn): in a soil that
-- holds at most 30 % of its dry mass in water, no block can ever overcome it, so nothing moves.
-- The paper's Sim 2 has the same events as Sim 1 at later times; they need particles whose mass
-- grows without bound, as in the paper's literal reading: rainslide run sim2 --reading paper.
-- For cohesion delaying avalanches in a soil that holds its water, see cohesion_delay.lua.
scenario { name = "sim2", preset = "sim2", horizon = 7500 }

on_start(function()
  local weight = param("mass") * (1 + param("water_capacity")) * param("gravity")
  say("cohesion %.2f against the weight of a saturated block %.3f: %s", param("cohesion"), weight,
      param("cohesion") > weight and "no slope can fail it" or "it can fail")
end)

when(function() return state.events > 0 end, function()
  say("first avalanche at t = %.1f (cohesion %.2f)", events()[1].trigger_time, param("cohesion"))
end)

require("narrate").events()
