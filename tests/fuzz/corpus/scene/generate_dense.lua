local scene = sand.scene {}
local rock = scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
scene:polyline { points = {{0, 0.2}, {0, 0}, {0.2, 0}, {0.2, 0.2}} }
print(sand.generate { scene = scene, region = {0.001, 0.001, 0.199, 0.1}, radius = {min = 0.008, max = 0.012}, layout = "dense", seed = 4 })
return scene
