-- sieve: Eratosthenes over an array made by the timed code, repeated R times.
local N = tonumber(arg and arg[1]) or 1000000
local R = 10

local function sieve(flags, n)
    local count = 0
    for i = 2, n do
        flags[i] = 1
    end
    for i = 2, n do
        if flags[i] ~= 0 then
            count = count + 1
            for k = i + i, n, i do
                flags[k] = 0
            end
        end
    end
    return count
end

local t = os.clock()
local flags = {}
local total = 0
for _ = 1, R do
    total = total + sieve(flags, N)
end
local dt = os.clock() - t
print(total)
print(dt)
