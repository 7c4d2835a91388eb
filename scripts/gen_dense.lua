-- gen_dense.lua: a dense random packing of discs with radii uniform in [min, max].
-- A workbench generation script: `scene` is the scene being edited (one run = one undo step).
local region = {0.0, 0.0, 0.3, 0.2}   -- x0, y0, x1, y1 (m)
local n = sand.generate { scene = scene, region = region, radius = { min = 0.004, max = 0.007 },
                          layout = "dense", seed = 1 }
print(string.format("dense packing: %d discs", n))
