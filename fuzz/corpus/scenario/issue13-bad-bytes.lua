at(0, function() error("bad bytes \255\254 here") end)
