-- narrate: tells the viewer about each avalanche as it starts and ends.
--
--   require("narrate").events()

local narrate = {}

-- Registers on_event callbacks that say where each avalanche starts and how big it was.
function narrate.events()
  on_event("start", function(ev)
    say("avalanche %d starts at t = %.1f near (%.0f, %.0f)", ev.id, ev.trigger_time, ev.x, ev.y)
  end)
  on_event("end", function(ev)
    say("avalanche %d is over: %d particles moved, %d left the slope", ev.id, ev.particles, ev.left)
  end)
end

return narrate
