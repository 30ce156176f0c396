every(1e-300, function() end)
every(1e-12, function() end)
