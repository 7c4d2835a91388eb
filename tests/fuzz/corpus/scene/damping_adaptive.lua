local scene = sand.scene { damping = "adaptive", search = "all_pairs" }
scene:material { density = 1000, kn = 1e5 }
scene:disc { x = 0, y = 0.01, radius = 0.01 }
scene:disc { x = 0, y = 0.035, radius = 0.01 }
return scene
