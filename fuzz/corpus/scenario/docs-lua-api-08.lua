at(20, function() rain(0); say("rain stopped") end)
at(5, function() say("five time units of sliding") end, "dynamics")
