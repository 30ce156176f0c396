when(function() return state.events >= 3 end, function() say("three avalanches"); stop() end)
