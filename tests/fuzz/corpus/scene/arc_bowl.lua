local scene = sand.scene {}
local rock = scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
scene:arc { center = {0, 0.5}, radius = 0.5, from = 200, to = 340 }
scene:disc { x = 0.1, y = 0.05, radius = 0.01 }
local sim = scene:simulate()
sim:run { time = 0.001 }
