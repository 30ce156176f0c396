at(100, function() export.csv("t100"); export.plots() end)
