scenario { name = "as_printed", preset = "sim3", reading = "paper" }
on_start(function() assert(param("gravity") == 9.81 and param("hydrology") == "unbounded") end)
