setmetatable(sand, { __index = function() return 1 end })
sand.scene = nil
local m = getmetatable("")
m.__index = nil
