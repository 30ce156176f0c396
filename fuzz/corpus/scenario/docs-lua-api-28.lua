-- (the test runs this to t = 5)
-- After every avalanche, the next one: the class sees only the avalanches, each paused at its end.
on_start(function() next_avalanche() end)
on_event("end", function() next_avalanche() end)
