on_start(function() say("\27]52;c;aGVsbG8=\7\27[2J") end)
on_step(function() for i = 1, 100 do say(string.rep("x", 4096)) end end)
