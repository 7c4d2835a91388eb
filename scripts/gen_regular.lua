-- gen_regular.lua: a regular (square lattice) packing of equal discs in a box.
-- A workbench generation script: `scene` is the scene being edited (Scripts menu, then
-- "Run on scene"; one run is one undo step). Edit the region and the radius to suit.
local region = {0.0, 0.0, 0.3, 0.2}   -- x0, y0, x1, y1 (m)
local n = sand.generate { scene = scene, region = region, radius = 0.005, layout = "regular" }
print(string.format("regular packing: %d discs", n))
