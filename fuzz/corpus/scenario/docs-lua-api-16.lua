when(function() return state.left > 0 end, function()
  say("%d particles have left the slope", state.left)
end)
