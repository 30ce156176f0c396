local storms = require "storms"
hyetograph(storms.pulses{ count = 3, duration = 20, gap = 40, intensity = 2 })
