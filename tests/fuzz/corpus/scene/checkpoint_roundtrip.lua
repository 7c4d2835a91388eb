local scene = sand.scene {}
local rock = scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
scene:segment { from = {-1, 0}, to = {1, 0} }
scene:disc { x = 0, y = 0.02, radius = 0.01 }
local sim = scene:simulate()
sim:run { steps = 10 }
sim:write_checkpoint("ck/a.sandck")
local b = sand.read_checkpoint("ck/a.sandck")
b:run { steps = 10 }
return b
