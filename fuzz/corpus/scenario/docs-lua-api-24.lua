say("hello")
print("slope", param("slope_angle"))
on_start(function() say("%d particles", state.particles) end)
