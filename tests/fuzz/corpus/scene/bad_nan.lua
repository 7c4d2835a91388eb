local scene = sand.scene {}
local rock = scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
scene:disc { x = 0/0, y = 0, radius = 0.01 }
