-- A small avalanche on Sim 1's 500 x 500 slope: a slippery channel 12 wide from x = 300 to the
-- toe slides from the first step (about 2 200 grains moving per step, on the sparse path).
--   rainslide run bench/small_avalanche.lua --until 0.02 --threads T --out DIR
scenario{ name = "small avalanche on 500 x 500", preset = "sim1" }
set{ grid_nx = 500, grid_ny = 500, slope_length = 1000, slope_width = 500, toe = 600 }
paint("friction_factor", function(x, y, f)
  if x >= 300 and x < 600 and y >= 200 and y < 212 then return 0.05 end
end)
paint("cohesion", function(x, y, c)
  if x >= 300 and x < 600 and y >= 200 and y < 212 then return 0 end
end)
