-- gen_graded.lua: a graded soil: radii uniform by mass (scripts/sizes.lua), packed densely
-- (scripts/packing.lua). A workbench generation script: `scene` is the scene being edited.
local sizes = require "sizes"
local packing = require "packing"
local region = {0.0, 0.0, 0.4, 0.25}  -- x0, y0, x1, y1 (m)
local radii = sizes.uniform_by_mass { min = 0.003, max = 0.009, count = 600 }
packing.dense { scene = scene, region = region, radii = radii }
print(string.format("graded packing: the scene has %d blocks", #scene))
