-- loop: nested integer loops with arithmetic and bit operations.
local N = tonumber(arg and arg[1]) or 2000

local function kernel(n)
    local s = 0
    for i = 0, n - 1 do
        for j = 0, n - 1 do
            s = (s * 31 + (i ~ j) + (j & 7)) & 0xffffff
        end
    end
    return s
end

local t = os.clock()
local r = kernel(N)
local dt = os.clock() - t
print(r)
print(dt)
