paint("cohesion", function(x, y, c)
  if x >= 20 and x < 30 then return 0.001 end   -- a weak band across the slope
end)
