local scene = sand.scene {}
local rock = scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
scene:segment { from = {-1, 0}, to = {1, 0} }
scene:disc { x = 0, y = 0.02, radius = 0.01 }
return scene
