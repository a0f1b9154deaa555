-- hostcalls: a kernel that spends its time calling into the host (Lua's C functions math.abs
-- and math.max; same loop as hostcalls.c).
local N = tonumber(arg and arg[1]) or 2000000

local abs, max = math.abs, math.max

local function run(n)
    local sum = 0
    for i = 0, n - 1 do
        local x = i % 1000 * 7919 % 1000 - 500
        sum = sum + max(abs(x), i & 255)
    end
    return sum
end

local t0 = os.clock()
local sum = run(N)
local dt = os.clock() - t0
print(sum)
print(dt)
