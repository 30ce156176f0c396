local storms = require "storms"
hyetograph(storms.drizzle{ intensity = 0.3 })
