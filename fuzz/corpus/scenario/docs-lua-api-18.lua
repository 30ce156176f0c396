on_start(function()
  local p = particle(0)
  say("particle 0 at (%.1f, %.1f), factor of safety %.2f", p.x, p.y, p.factor_of_safety)
  -- alone and at rest on the first step, both factors of safety agree
  assert(math.abs(p.factor_of_safety - p.infinite_slope_factor_of_safety) < 1e-9)
end)
