set { slope_angle = param("slope_angle") - 5 }
on_start(function() say("slope %.0f degrees", param("slope_angle")) end)
