local scene = sand.scene {}
local rock = scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
local w = scene:segment { from = {-1, 0}, to = {1, 0} }
local id = scene:disc { x = 0, y = 0.02, radius = 0.01 }
scene:disc { x = 0.1, y = 0.02, radius = 0.01 }
local sim = scene:simulate()
sim:remove_wall(w)
sim:remove_block(id)
print(#sim:contacts(), sim:effects()[1])
sim:run { steps = 5 }
