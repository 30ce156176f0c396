on_start(function()
  local I = analytic.critical_rain_intensity{ horizon = 3000, slope_angle = 35 }
  -- at that intensity the factor of safety reaches 1 exactly at the horizon
  local fs = analytic.factor_of_safety{ t = 3000, slope_angle = 35, intensity = I }
  assert(math.abs(fs - 1) < 1e-6)
  local s, r_u = analytic.water{ t = 3000, intensity = I }
  say("rain of I = %.3f fails a 35 degree block by t = 3000 (S %.2f, r_u %.2f)", I, s, r_u)
  assert(analytic.critical_rain_intensity{ horizon = 3000, slope_angle = 15 } == math.huge)
end)
