-- cohesion_delay: one slope, two soils. The lower half across (y >= 25) has the cohesion
-- of the upper half (y < 25) times 1.5, painted before the run; the rain is the same everywhere.
-- Watch: the weak half fails first; the strong half needs a higher pore pressure, so its
-- avalanches come later (the paper's Sim 2: cohesion delays the events). Press v for the
-- cohesion field view to see the two halves.
scenario { name = "cohesion_delay", preset = "sim1", horizon = 3000 }

local split = 25  -- [cm] across the slope

paint("cohesion", function(x, y, cohesion)
  if y >= split then return 1.5 * cohesion end
end)

local first = {}
on_event("start", function(ev)
  local half = ev.y >= split and "strong" or "weak"
  if first[half] then return end
  first[half] = ev.trigger_time
  say("first avalanche in the %s half at t = %.0f, r_u %.3f", half, ev.trigger_time,
      state.mean_pore_pressure_ratio)
  if first.weak and first.strong then
    say("half again as much cohesion delayed the first avalanche by %.0f s",
        first.strong - first.weak)
  end
end)
