-- trigger_vs_slope: Fig. 3b with its printed values (m = 0.01, c' = 0.1, mu_s 1.15 -> 0.45).
-- One isolated particle (a 1 x 1 grid, so no neighbours push it) on a slope, with constant mass
-- (no rain water) and friction falling with time (Eq. 9). It starts to slide at the trigger time
-- T of Eq. 18. Change the slope and run again:
--   rainslide run scenarios/trigger_vs_slope.lua --set slope_angle=30
-- Watch: the simulated trigger time matches Eq. 18 within one step; steeper slopes fail sooner.
-- Read in cgs (g = 981 cm/s^2), c' = 0.1 dyn is a hundredth of the weight m g = 9.8 dyn, and T
-- is finite between about 25 and 49 degrees, the printed figure's shape. With g = 9.81 the
-- cohesion would exceed the whole weight and nothing would ever slide (docs/reproduction.md).
scenario { name = "trigger_vs_slope", horizon = 500 }

set {
  grid_nx = 1, grid_ny = 1, toe = -1,
  mass = 0.01, cohesion = 0.1, cohesion_noise = 0, friction_spread = 0,
  static_friction_dry = 1.15, static_friction_wet = 0.45,
  dynamic_friction_dry = 0.45, dynamic_friction_wet = 0.3,
  friction_driver = "time", lubrication_rate = 0.01,
  rain_intensity = 0,   -- constant mass: Eq. 18 holds exactly
  slope_angle = 40,
}

on_start(function()
  say("Eq. 18 for these parameters:")
  for angle = 25, 50, 5 do
    say("  slope %2d deg: T = %.2f", angle, analytic.trigger_time{ slope_angle = angle })
  end
end)

on_event("start", function(ev)
  local expected = analytic.trigger_time{ slope_angle = param("slope_angle") }
  say("slope %.1f deg: the particle triggered at t = %.2f; Eq. 18 gives T = %.2f",
      param("slope_angle"), ev.trigger_time, expected)
  stop()
end)
