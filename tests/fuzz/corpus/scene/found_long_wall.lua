local scene = sand.scene {}
scene:material { density = 2650, kn = 1e6 }
scene:segment { from = {-1e9, 0}, to = {1e9, 0} }
scene:disc { x = 0, y = 0.01, radius = 0.001 }
local sim = scene:simulate()
