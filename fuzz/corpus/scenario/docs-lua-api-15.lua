every(10, function() say("rain clock %.1f, dynamics clock %.1f", clock.rain, clock.dynamics) end)
