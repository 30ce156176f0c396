at(0, function() while true do end end)
