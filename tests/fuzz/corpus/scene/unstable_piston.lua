local s = sand.scene { gravity = {0, 0} }
s:material { density = 2650, kn = 1e6 }
s:segment { from = {-0.1, -0.1}, to = {-0.1, 0.1}, velocity = {300, 0} }
s:disc { x = 0, y = 0, radius = 0.01 }
local sim = s:simulate()
local ok, err = pcall(function() sim:run { steps = 1000 } end)
print(ok, err)
