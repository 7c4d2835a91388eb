local scene = sand.scene {}
local rock = scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
scene:segment { from = {-1, 0}, to = {1, 0} }
sand.generate { scene = scene, shape = "polygon", vertices = {min = 4, max = 6}, region = {-0.1, 0.001, 0.1, 0.1}, radius = 0.01, seed = 2 }
return scene
