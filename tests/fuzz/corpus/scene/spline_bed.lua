local scene = sand.scene {}
local rock = scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
scene:spline { points = {{0, 0.5}, {0.5, 0.1}, {1, 0}, {2, 0}}, boundary = "natural" }
scene:spline { points = {{0, 1}, {1, 0.8}, {2, 0.9}}, boundary = { start_angle = -10, end_angle = 5 }, max_curvature = 0.1 }
scene:disc { x = 0.1, y = 0.6, radius = 0.01 }
return scene
