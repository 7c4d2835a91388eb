local scene = sand.scene {}
local rock = scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
scene:polyline { points = {{-0.2, 0.3}, {-0.2, 0}, {0.2, 0}, {0.2, 0.3}} }
scene:polygon { vertices = {{0, 0.01}, {0.03, 0.01}, {0.03, 0.04}, {0, 0.04}} }
scene:polygon { vertices = {{0.05, 0.01}, {0.08, 0.01}, {0.065, 0.04}} }
scene:disc { x = -0.05, y = 0.03, radius = 0.01 }
return scene
