-- (the test runs this to t = 60)
-- (the test expects "bookmarks: start, t40")
at(1, function() snapshot("start") end)
at(40, function() snapshot("t40") end)
at(50, function()
  local names = {}
  for _, b in ipairs(bookmarks()) do names[#names + 1] = b.name end
  say("bookmarks: %s", table.concat(names, ", "))
end)
