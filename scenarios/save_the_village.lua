-- save_the_village: a storm soaks a slope above a village. Left alone, the slope fails and the
-- avalanche runs out into the houses. Before the slope gives (t = 8) the class may do one thing:
-- drain the slope, build a wall below the toe, or plant roots on it. Each is one branch: lane A
-- does nothing, lane B does the one thing, and the end of the run says, lane by lane, whether the
-- village was hit and why in terms of the factor of safety (FS = resisting / driving force):
--   a drain keeps the water, and so the pore pressure, low: FS stays above 1, nothing slides;
--   a wall changes no FS: the slope fails as before, the wall stops the runout and takes its force;
--   roots add cohesion, FS rises by c / T: whether that is enough depends on how wet it gets.
-- The try is chosen below (TRY), or on the `:` line at any moment: :branch(drain_the_slope)
-- (or build_a_wall, plant_roots). docs/classroom.md, "Save the village".
scenario { name = "save_the_village", preset = "sim1", horizon = 60 }

set {
  grid_nx = 20, grid_ny = 12, slope_length = 40, slope_width = 12, toe = 20,
  slope_angle = 24, rain_intensity = 2, rain_rate = 0.02, initial_saturation = 0,
  infiltration_lag = 5, drainage_rate = 1e-3,
}

-- The village in the runout zone, and the slope above it.
asset { name = "village", x = 27, y = 2, w = 5, h = 8 }
local slope = { x = 0, y = 0, w = 20, h = 12 }

TRY = TRY or "drain"  -- "drain", "wall", "roots" or "none"
local tried = "nothing"  -- what this lane did

function drain_the_slope()
  drain { x = slope.x, y = slope.y, w = slope.w, h = slope.h, level = 0.2 }
  tried = "a drain"
end

function build_a_wall()
  wall { x = 23, y = 0, h = 12 }
  tried = "a wall at x = 23"
end

function plant_roots()
  roots { x = slope.x, y = slope.y, w = slope.w, h = slope.h, cohesion = 0.01 }
  tried = "roots (+0.01 cohesion)"
end

local tries = { drain = drain_the_slope, wall = build_a_wall, roots = plant_roots }

at(8, function()
  say("t = 8: smallest FS %.3f, r_u %.2f: the storm goes on", state.min_factor_of_safety,
      state.mean_pore_pressure_ratio)
  if tries[TRY] then branch(tries[TRY], TRY) end
end)

local least_fs = math.huge
on_step(function()
  least_fs = math.min(least_fs, state.min_factor_of_safety)
end)

on_event("hit", function(hit)
  say("%s: the avalanche %d reaches the %s with %.3g of kinetic energy", tried, hit.event,
      hit.asset, hit.kinetic_energy)
end)

at(60, function()
  local hit = #hits() > 0
  say("%s: the village is %s; the smallest FS on the slope fell to %.3f (%s 1)%s", tried,
      hit and "HIT" or "safe", least_fs, least_fs < 1 and "below" or "above",
      wall_force() > 0 and string.format(", the wall holds %.3g", wall_force()) or "")
end)
