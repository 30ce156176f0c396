every(50, function()
  local biggest = 0
  for _, ev in ipairs(events()) do biggest = math.max(biggest, ev.particles) end
  say("%d avalanches, the biggest moved %d particles", #events(), biggest)
end)
