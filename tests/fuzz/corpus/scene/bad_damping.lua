local scene = sand.scene { damping = { kind = "strong" } }
