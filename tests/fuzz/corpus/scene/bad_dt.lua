local scene = sand.scene { dt = 0.01 }
scene:material { density = 2650, kn = 1e6 }
scene:disc { x = 0, y = 0, radius = 0.01 }
return scene
