-- Dry debris flow down a spline channel from a released reservoir, measured at three stations.
-- Run:   sand-run examples/debris_flow_stations.lua --out out/stations --plots
-- Look at: out/stations/station-*-depth.png (the flow depth rising and falling as the surge
-- passes each station, later and lower downstream), station-*-profile.png (velocity profiles:
-- fastest at the free surface, slip at the bed), station-*-passed.png (the area passed reaches
-- the reservoir's whole area at the upper stations), front.png / front-speed.png (the main
-- mass's front and the 95th-percentile front), deposit.png (the final deposit's top, bottom and
-- thickness along x), tracks.png (three discs from the top, middle and bottom of the reservoir).
-- The CSV files beside them hold the numbers (see docs/debris-flow.md).

local scene = sand.scene { gravity = {0, -9.81}, dt_safety = 0.2, seed = 2,
                           domain = {-1.0, -1.0, 8.0, 3.0} }
local rock = scene:material { name = "rock", density = 2650, kn = 1e7, kt = 5e6,
                              friction = 0.5, restitution = 0.3 }
-- Surveyed bed: steep at the top, easing out into a flat run-out (a cubic spline, an LWall).
local bed = {{0.0, 1.0}, {0.5, 0.8}, {1.0, 0.5}, {1.6, 0.2}, {2.4, 0.03}, {3.4, 0.0}, {5.0, 0.0}}
scene:spline { points = bed, boundary = { start_angle = -20, end_angle = 0 }, max_curvature = 0.25,
               material = rock }
scene:polyline { points = {{-0.4, 1.6}, {-0.4, 1.0}, {0.0, 1.0}}, material = rock }
local gate = scene:segment { from = {0.0, 1.0}, to = {0.0, 1.6}, material = rock }
local n = sand.generate { scene = scene, region = {-0.39, 1.001, -0.001, 1.4},
                          radius = {min = 0.008, max = 0.012}, layout = "dense",
                          material = rock, seed = 5 }

-- Three stations at surveyed points (the spline passes through them exactly), each a 0.3 m
-- line along the bed normal; the normal is estimated from the neighbouring survey points.
for _, k in ipairs {3, 4, 5} do
  local p, a, b = bed[k], bed[k - 1], bed[k + 1]
  local tx, ty = b[1] - a[1], b[2] - a[2]
  local len = math.sqrt(tx * tx + ty * ty)
  local nx, ny = -ty / len, tx / len
  scene:station { name = string.format("x%.1f", p[1]), from = p, to = {p[1] + 0.3 * nx, p[2] + 0.3 * ny} }
end
scene:front { direction = {1, 0}, percentile = 0.95, bin = 0.05 }
-- Track three discs: the dense generator fills the reservoir from the bottom up, so the first,
-- middle and last ids start near its bottom, middle and top.
scene:track { id = {0, n // 2, n - 1} }
local sim = scene:simulate()
local area = 0
for _, b in ipairs(sim:blocks()) do area = area + math.pi * b.radius ^ 2 end
print(string.format("reservoir: %d discs, %.4f m^2; stages: %s", n, area, table.concat(sim:effects(), ", ")))
sim:run { time = 0.4 }      -- settle behind the gate
sim:remove_wall(gate)       -- release
for _ = 1, 25 do
  sim:run { time = 0.1 }
  local f = sim:probe("front")
  print(string.format("t = %.1f s: main-mass front %.3f m (%d of %d discs), 95%% front %.3f m, "
                      .. "main-front speed %.2f m/s", sim.time, f.main_front, f.main_count, f.blocks,
                      f.percentile_front, f.speed_main))
end
for _, name in ipairs { "x1.0", "x1.6", "x2.4" } do
  local s = sim:probe(name)
  print(string.format("station %s: area passed %.4f m^2 (%.0f%% of the reservoir)", name, s.passed_area,
                      100 * s.passed_area / area))
end
