scenario { name = "wet_spring", preset = "sim1", horizon = 500, seed = 7 }
on_start(function() assert(param("gravity") == 981 and param("friction_driver") == "effective_stress") end)
