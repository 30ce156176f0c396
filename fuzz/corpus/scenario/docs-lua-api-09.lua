every(100, function()
  say("t = %.0f, KE = %.3g, moving %d", clock.rain, state.kinetic_energy, state.moving)
end)
