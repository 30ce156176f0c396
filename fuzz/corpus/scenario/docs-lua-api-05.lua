rain(2)
at(30, function() rain(0) end)
