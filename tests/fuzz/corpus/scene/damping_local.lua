local scene = sand.scene { damping = { kind = "local", alpha = 0.3 } }
scene:material { density = 1000, kn = 1e5 }
scene:segment { from = {-1, 0}, to = {1, 0} }
scene:disc { x = 0, y = 0.01, radius = 0.01 }
return scene
