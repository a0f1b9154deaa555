-- binarytrees: the Benchmarks Game's allocation kernel (tables, garbage collected).
local N = tonumber(arg and arg[1]) or 16

local function make(depth)
    if depth > 0 then
        return { make(depth - 1), make(depth - 1) }
    end
    return {}
end

local function check(t)
    if not t[1] then
        return 1
    end
    return 1 + check(t[1]) + check(t[2])
end

local t0 = os.clock()
local min_depth, max_depth = 4, math.max(6, N)
local total = check(make(max_depth + 1))
local long_lived = make(max_depth)
for d = min_depth, max_depth, 2 do
    local iterations = 1 << (max_depth - d + min_depth)
    for _ = 1, iterations do
        total = total + check(make(d))
    end
end
total = total + check(long_lived)
local dt = os.clock() - t0
print(total)
print(dt)
