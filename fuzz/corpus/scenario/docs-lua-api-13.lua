on_start(function() say("%d particles on the slope", state.particles) end)
