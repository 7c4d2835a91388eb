collectgarbage("stop")
collectgarbage("setpause", 1000)
print(collectgarbage("count"))
setmetatable({}, { __gc = function() while true do end end })
