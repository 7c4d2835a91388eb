local scene = sand.scene {}
local rock = scene:material { density = 2650, kn = 1e6, friction = 0.5, restitution = 0.5 }
scene:polygon { vertices = {{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}} }
