when(function() return state.moving > 100 end, function() pause() end)
