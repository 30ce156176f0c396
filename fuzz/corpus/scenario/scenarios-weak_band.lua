-- weak_band: a band across the slope where the soil has almost no cohesion (say, an old
-- landslide scar), painted with a function of (x, y).
-- Watch: the first avalanches start inside the band (20 <= x < 30), long before the rest of
-- the slope moves; then the band undercuts what lies above it.
scenario { name = "weak_band", preset = "sim1", horizon = 1000 }

local band_from, band_to = 20, 30

-- Steep enough that on the weakest cells friction alone cannot hold a grain without cohesion;
-- with it, the rest of the slope holds until the pore pressure has risen (t ~ 250 s).
set { slope_angle = 27 }

paint("cohesion", function(x, y, cohesion)
  if x >= band_from and x < band_to then return 0 end
  return cohesion   -- keep the rest as it is
end)

on_event("start", function(ev)
  local inside = ev.x >= band_from and ev.x < band_to
  say("avalanche %d starts at x = %.1f (%s the weak band)", ev.id, ev.x,
      inside and "inside" or "outside")
end)
