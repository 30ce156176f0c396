lesson(function() wait_until(0/0) end)
