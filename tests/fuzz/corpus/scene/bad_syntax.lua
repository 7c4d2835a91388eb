local scene = sand.scene {
scene:material { density = 1 }
