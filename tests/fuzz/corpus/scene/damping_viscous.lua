local scene = sand.scene { damping = { kind = "viscous", c = 2 }, gravity = {0, -1} }
scene:material { density = 1000, kn = 1e5 }
scene:disc { x = 0, y = 0.01, radius = 0.01 }
return scene
