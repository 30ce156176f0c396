every(100, function()
  assert(state.mean_saturation >= 0 and state.mean_saturation <= 1)
  assert(state.max_pore_pressure_ratio <= param("saturated_pore_pressure_ratio"))
  say("t = %.0f: soil %.0f %% full, r_u %.3f, smallest FS %.3f", clock.rain,
      100 * state.mean_saturation, state.mean_pore_pressure_ratio, state.min_factor_of_safety)
end)
