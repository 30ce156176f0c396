-- (the test runs this to t = 3000)
-- (the test expects no avalanche)
-- (the test expects "rain stopped at t = 20.00")
scenario { name = "sim1b", preset = "sim1", horizon = 3000 }

at(20, function()
  rain(0)
  say("rain stopped at t = %.2f", clock.rain)
end)
