at(0, function() rain(1e308) end)
