local cs = {}
for i = 1, 1e7 do cs[i] = coroutine.create(function() end) end
