-- gen_polygons.lua: random convex polygonal blocks (PBlocks, 4 to 7 vertices) on a lattice.
-- A workbench generation script: `scene` is the scene being edited (one run = one undo step).
local region = {0.0, 0.0, 0.4, 0.3}   -- x0, y0, x1, y1 (m)
local n = sand.generate { scene = scene, shape = "polygon", vertices = { min = 4, max = 7 },
                          region = region, radius = { min = 0.015, max = 0.025 },
                          layout = "hexagonal", seed = 2 }
print(string.format("polygons: %d blocks", n))
