-- Bidisperse flow: large (12 mm) and small (6 mm) discs, mixed at random, flow down a 28-degree
-- chute onto a flat run-out; shear brings the large discs to the surface (kinetic sieving).
-- Run:   sand-run examples/segregation_flow.lua --out out/segregation --plots
--        sand examples/segregation_flow.lua --run    (the workbench: colour by stratigraphy)
-- Look at: the printed segregation measure (mean height of large minus small discs, overall
-- and within narrow vertical columns, which is what tells on a slope) before and after; segregation.png / .csv
-- (its history); strata.csv (where each band of initial height ended up: mean x and y); in
-- the workbench, choose "stratigraphy (y0 bands)" in the colour menu to see the bands shear
-- and fold (large and small discs share one material, so size is what the eye separates).

local scene = sand.scene { gravity = {0, -9.81}, dt_safety = 0.2, seed = 4,
                           domain = {-1.0, -1.0, 7.0, 3.0} }
local rock = scene:material { name = "rock", density = 2650, kn = 1e7, kt = 5e6,
                              friction = 0.5, restitution = 0.3 }
local slope = math.rad(28)
local len = 2.0
local x1, y1 = len * math.cos(slope), 1.0 - len * math.sin(slope)
scene:polyline { points = {{-0.5, 1.8}, {-0.5, 1.0}, {0.0, 1.0}, {x1, y1}, {x1 + 3.0, y1}}, material = rock }
local gate = scene:segment { from = {0.0, 1.0}, to = {0.0, 1.8}, material = rock }
-- Three small discs for each large one (equal areas of each size), shuffled.
local radii = {}
for k = 1, 600 do radii[k] = (k % 4 == 0) and 0.012 or 0.006 end
for k = #radii, 2, -1 do
  local j = math.random(k)
  radii[k], radii[j] = radii[j], radii[k]
end
local n = sand.generate { scene = scene, region = {-0.49, 1.001, -0.001, 1.7}, radii = radii,
                          layout = "dense", material = rock, seed = 6 }
scene:segregation { split = 0.009, bands = 8 }
scene:front { direction = {math.cos(slope), -math.sin(slope)}, percentile = 0.95 }
local sim = scene:simulate()

local function report(when)
  local g = sim:probe("segregation")
  print(string.format("%s: %d large, %d small; mean height large %.3f m, small %.3f m, "
                      .. "difference %.4f m; within 4-radius columns %.4f m",
                      when, g.large, g.small, g.large_y, g.small_y, g.difference, g.local_difference))
end
print(string.format("%d discs", n))
sim:run { time = 0.4 }
report("settled behind the gate")
sim:remove_wall(gate)
sim:run { time = 2.6 }
report("after the flow")
