on_event("start", function(ev) say("avalanche %d at (%.0f, %.0f)", ev.id, ev.x, ev.y) end)
on_event("end", function(ev) say("%d particles moved", ev.particles) end)
