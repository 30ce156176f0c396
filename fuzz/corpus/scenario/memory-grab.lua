on_start(function() local t = {} for i = 1, 1e9 do t[i] = string.rep("y", 1000) .. i end end)
