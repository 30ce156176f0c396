-- sim1: Simulation 1 of the paper (Table 1, Sec. 3.1): steady rain on a 50 x 50 grid.
-- Watch: the soil is full of water within a minute, but the pore pressure at the sliding
-- surface (r_u) rises slowly, because the water takes time to get down there; the smallest
-- factor of safety falls toward 1, and from about t = 980 s avalanches of many sizes follow each
-- other (stick-slip: the kinetic energy comes in bursts).
scenario { name = "sim1", preset = "sim1", horizon = 3000 }

local narrate = require "narrate"
narrate.events()
narrate.water(250)
