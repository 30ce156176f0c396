on_start(function()
  local T = analytic.trigger_time_saturated{ slope_angle = 35 }
  -- the same as Eq. 18 with mu_inf = mu (1 - r_sat) and w0 = 1 / tau
  local eq18 = analytic.trigger_time{ slope_angle = 35,
    mass = param("mass") * (1 + param("water_capacity")),
    static_friction_wet = param("static_friction_dry") * (1 - param("saturated_pore_pressure_ratio")),
    lubrication_rate = 1 / param("infiltration_lag") }
  assert(math.abs(T - eq18) < 1e-6 * T)
  say("a saturated 35 degree block slides after %.0f s", T)
end)
