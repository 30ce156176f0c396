-- sweep_runout: a sweep file, not a scenario. Run it with
--   rainslide sweep scenarios/sweep_runout.lua --out runs/runout
-- How far do the grains run out on a steeper slope? Sim 1 at two slope angles, two seeds each,
-- with a figure of our own beside the built-in ones: the longest distance any grain travelled
-- down the slope. sweep.csv gets a "runout" column and plots/runout_vs_slope_angle.png.
sweep {
  scenario = "sim1",
  vary = { "slope_angle=22,24" },
  seeds = "1..2",
  horizon = 1200,
  summary = function(run)
    local longest = 0
    for i = 1, #run.x do
      longest = math.max(longest, run.x[i] - run.x0[i])
    end
    return { runout = longest }
  end,
}
