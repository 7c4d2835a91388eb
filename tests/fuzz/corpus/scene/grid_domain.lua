local scene = sand.scene { search = "grid", domain = {-1, -1, 1, 1}, seed = 3, dt = 1e-5, thickness = 0.1 }
scene:material { name = "a", density = 1000, kn = 1e5 }
scene:material { name = "b", density = 3000, kn = 2e5, kt = 1e5, friction = 0.2 }
scene:disc { x = 0, y = 0.9995, radius = 0.01, velocity = {0, 50}, material = "b" }
return scene
