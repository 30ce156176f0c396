local peak = 0
on_step(function() peak = math.max(peak, state.kinetic_energy) end)
