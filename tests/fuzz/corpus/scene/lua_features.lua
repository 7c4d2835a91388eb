local t = {}
for i = 1, 100 do t[i] = string.rep("x", i % 7) .. i end
table.sort(t)
local co = coroutine.wrap(function() for i = 1, 3 do coroutine.yield(i) end end)
print(co(), co(), math.floor(3.7), utf8.char(72), os.clock() >= 0, select("#", 1, 2))
print(string.format("%5.2f", math.pi), ("abc"):upper(), #t)
