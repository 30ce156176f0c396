-- Fig. 3b's printed values, read in cgs: finite between about 25 and 49 degrees
local T = analytic.trigger_time{ slope_angle = 40, mass = 0.01, cohesion = 0.1,
                                 static_friction_wet = 0.45, lubrication_rate = 0.01 }
assert(T > 0 and T < math.huge)
say("Eq. 18 at 40 degrees: T = %.1f", T)
