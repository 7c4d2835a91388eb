-- Granular column collapse study: run-out versus aspect ratio a = H/L for a = 0.5, 1, 2, 4,
-- several seeds each, against the quasi-2D scaling of Lajeunesse et al. (2005):
-- dL/L ~ 1.2 a for small a and ~ 1.9 a^(2/3) for large a.
-- Run:   sand-run examples/column_collapse_study.lua --out out/column_study
-- Look at: out/column_study/runout.png (mean and spread of dL/L per aspect ratio, main-mass
-- front and 95th-percentile front, next to the two scaling laws) and runout.csv (every run).
-- The material sets `rolling` (rolling resistance), as 2D DEM studies do: without it lone discs
-- keep rolling on the floor and the run-out is several times the experiments' (set it to 0 to
-- see). Measured figures for both: docs/debris-flow.md.
-- Each column holds about `discs` discs (its width L follows from the aspect ratio), so every
-- run costs about the same; raise `discs` and `seeds` for a real study.

local discs = 200
local seeds = 5
local aspects = {0.5, 1, 2, 4}
local r_mean = 0.0025          -- m (radii 2 - 3 mm)
local rolling = 0.1
local packing = 0.82           -- area fraction of a dense random packing of discs

local function run(aspect, seed)
  local L = math.sqrt(discs * math.pi * r_mean ^ 2 / (packing * aspect))
  local H = aspect * L
  local scene = sand.scene { gravity = {0, -9.81}, dt_safety = 0.2, seed = seed }
  local glass = scene:material { name = "glass", density = 2500, kn = 2e6, kt = 1e6,
                                 friction = 0.5, restitution = 0.5, rolling = rolling }
  scene:polyline { points = {{0, H * 1.5}, {0, 0}, {L * (2 + 8 * aspect), 0}}, material = glass }
  local gate = scene:segment { from = {L + 0.0005, 0}, to = {L + 0.0005, H * 1.5}, material = glass }
  local n = sand.generate { scene = scene, region = {0.0005, 0.0005, L, H},
                            radius = {min = 0.002, max = 0.003}, layout = "dense",
                            material = glass, seed = seed }
  scene:front { direction = {1, 0}, percentile = 0.95 }
  local sim = scene:simulate()
  sim:run { time = 0.25 }      -- settle in the box
  -- The settled column: its width is L; its height (the settled top) sets the real aspect ratio.
  local top = 0
  for _, b in ipairs(sim:blocks()) do top = math.max(top, b.y + b.radius) end
  sim:remove_wall(gate)        -- release
  local t, e0 = 0, nil
  repeat                       -- until it stops (kinetic energy 1e-4 of its peak), at most 1.2 s
    sim:run { time = 0.05 }
    t = t + 0.05
    local k = sim:energy().kinetic
    e0 = math.max(e0 or 0, k)
  until (t > 0.3 and k < 1e-4 * e0) or t >= 1.2
  local f = sim:probe("front")
  return { a = top / L, L = L, n = n, main = (f.main_front - L) / L, p95 = (f.percentile_front - L) / L,
           t = t, lone = f.blocks - f.main_count }
end

local rows, summary = {}, {}
for _, a in ipairs(aspects) do
  local s = { a = 0, main = {}, p95 = {} }
  for seed = 1, seeds do
    local r = run(a, seed)
    rows[#rows + 1] = { a, seed, r.a, r.L, r.n, r.main, r.p95, r.lone, r.t }
    s.a = s.a + r.a / seeds
    s.main[#s.main + 1], s.p95[#s.p95 + 1] = r.main, r.p95
    print(string.format("a = %.1f (settled %.2f), seed %d: %d discs, dL/L = %.2f (main mass), %.2f (95%%), "
                        .. "%d discs outside the main mass, measured %.2f s after the release",
                        a, r.a, seed, r.n, r.main, r.p95, r.lone, r.t))
  end
  summary[#summary + 1] = s
end

local function stats(list)
  local m, lo, hi = 0, math.huge, -math.huge
  for _, v in ipairs(list) do m, lo, hi = m + v / #list, math.min(lo, v), math.max(hi, v) end
  return m, lo, hi
end

sand.write_csv { file = "runout.csv",
                 columns = {"aspect", "seed", "settled_aspect", "L", "discs", "dL_L_main", "dL_L_p95",
                            "outside_main", "stop_time"},
                 rows = rows }
local main_pts, p95_pts, lo_pts, hi_pts, small, large = {}, {}, {}, {}, {}, {}
for _, s in ipairs(summary) do
  local m, lo, hi = stats(s.main)
  local p = stats(s.p95)
  main_pts[#main_pts + 1], p95_pts[#p95_pts + 1] = {s.a, m}, {s.a, p}
  lo_pts[#lo_pts + 1], hi_pts[#hi_pts + 1] = {s.a, lo}, {s.a, hi}
  print(string.format("a = %.2f: dL/L main mass %.2f (min %.2f, max %.2f over %d seeds), 95%% front %.2f; "
                      .. "Lajeunesse %.2f", s.a, m, lo, hi, #s.main, p,
                      s.a < 1.8 and 1.2 * s.a or 1.9 * s.a ^ (2 / 3)))
end
for k = 0, 40 do
  local a = 0.3 * (5 / 0.3) ^ (k / 40)
  small[#small + 1], large[#large + 1] = {a, 1.2 * a}, {a, 1.9 * a ^ (2 / 3)}
end
local ok, err = pcall(sand.plot, {
  file = "runout.png", title = string.format("Column collapse: run-out vs aspect ratio, rolling = %g; lines: Lajeunesse et al. 2005", rolling),
  x_label = "aspect ratio a = H / L", y_label = "dL / L", log_x = true, log_y = true,
  series = { { name = "main mass (mean)", points = main_pts, markers = true },
             { name = "main mass (min)", points = lo_pts, markers = true },
             { name = "main mass (max)", points = hi_pts, markers = true },
             { name = "95% front (mean)", points = p95_pts, markers = true },
             { name = "1.2 a", points = small },
             { name = "1.9 a^(2/3)", points = large } } })
if not ok then print(err) end
