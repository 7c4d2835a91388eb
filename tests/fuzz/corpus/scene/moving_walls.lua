local scene = sand.scene {}
local rock = scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
scene:segment { from = {-0.2, 0}, to = {0.2, 0} }
scene:segment { from = {-0.1, 0}, to = {-0.1, 0.1}, velocity = {0.5, 0} }
scene:segment { from = {0.05, 0}, to = {0.05, 0.1}, remove_at = 0.0005 }
scene:disc { x = 0, y = 0.011, radius = 0.01 }
return scene
