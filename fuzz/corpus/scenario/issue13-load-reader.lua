on_start(function()
  local spin = function() while true do end end
  for i = 1, 300000 do load(spin) end
end)
at(1, function() while true do load(function() while true do end end) end end)
